#include "scenario/xml_tags.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace tandem {

XmlTags XmlTags::OfFile(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the " + what);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return XmlTags(buffer.str(), file.string());
}

XmlTag XmlTags::Root(std::initializer_list<const char*> names, const std::string& expected) {
  const std::optional<XmlTag> root = Next();
  if (!root) Fail(1, "no XML element; " + expected);
  if (std::none_of(names.begin(), names.end(), [&](const char* name) { return root->name == name; })) {
    Fail(root->line, "the root element is <" + root->name + ">; " + expected);
  }
  return *root;
}

std::optional<XmlTag> XmlTags::Next() {
  while (true) {
    const std::size_t open = text_.find('<', pos_);
    if (open == std::string::npos) return std::nullopt;
    line_ += static_cast<int>(
        std::count(text_.begin() + static_cast<long>(pos_), text_.begin() + static_cast<long>(open), '\n'));
    pos_ = open;
    if (Skip("<!--", "-->") || Skip("<?", "?>") || Skip("<!", ">")) continue;
    return ReadTag();
  }
}

void XmlTags::Fail(int line, const std::string& what) const {
  throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
}

bool XmlTags::Skip(const std::string& start, const std::string& stop) {
  if (text_.compare(pos_, start.size(), start) != 0) return false;
  const std::size_t close = text_.find(stop, pos_ + start.size());
  if (close == std::string::npos) Fail(line_, "unterminated '" + start + "'; expected '" + stop + "'");
  line_ += static_cast<int>(
      std::count(text_.begin() + static_cast<long>(pos_), text_.begin() + static_cast<long>(close), '\n'));
  pos_ = close + stop.size();
  return true;
}

XmlTag XmlTags::ReadTag() {
  XmlTag tag;
  tag.line = line_;
  std::size_t i = pos_ + 1;
  if (i < text_.size() && text_[i] == '/') {
    tag.end = true;
    ++i;
  }
  const std::size_t name_end = text_.find_first_of(" \t\r\n/>", i);
  if (name_end == std::string::npos || name_end == i) Fail(line_, "malformed XML tag");
  tag.name = text_.substr(i, name_end - i);
  i = name_end;
  while (true) {
    i = text_.find_first_not_of(" \t\r\n", i);
    if (i == std::string::npos) Fail(tag.line, "unterminated tag <" + tag.name + ">");
    if (text_[i] == '>') break;
    if (text_.compare(i, 2, "/>") == 0) {
      tag.self_closing = true;
      ++i;
      break;
    }
    const std::size_t equals = text_.find('=', i);
    if (equals == std::string::npos || equals + 1 >= text_.size())
      Fail(tag.line, "malformed attribute in <" + tag.name + ">");
    const char quote = text_[equals + 1];
    const std::size_t close = quote == '"' || quote == '\'' ? text_.find(quote, equals + 2) : std::string::npos;
    if (close == std::string::npos) Fail(tag.line, "unquoted or unterminated attribute in <" + tag.name + ">");
    std::string key = text_.substr(i, equals - i);
    key.erase(std::remove_if(key.begin(), key.end(), [](char c) { return c == ' ' || c == '\t'; }), key.end());
    tag.attributes[key] = text_.substr(equals + 2, close - equals - 2);
    i = close + 1;
  }
  line_ +=
      static_cast<int>(std::count(text_.begin() + static_cast<long>(pos_), text_.begin() + static_cast<long>(i), '\n'));
  pos_ = i + 1;
  return tag;
}

}  // namespace tandem
