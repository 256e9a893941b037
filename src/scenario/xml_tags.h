#pragma once

#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>

// A reader of the XML that SUMO's own files hold (.net.xml, .sumocfg): tags
// with quoted attributes; comments, processing instructions and text are
// skipped. Internal to the scenario loader.
namespace tandem {

// One start or end tag: its name, attributes, whether it closes itself, and line.
struct XmlTag {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool self_closing{false};
  bool end{false};
  int line{};
};

class XmlTags {
 public:
  XmlTags(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}
  // The text of `file`; an InputError "FILE: cannot read the <what>" where
  // it cannot be read.
  static XmlTags OfFile(const std::filesystem::path& file, const std::string& what);

  // The first element, which must be one of `names`; an InputError that
  // ends in `expected` where it is not.
  XmlTag Root(std::initializer_list<const char*> names, const std::string& expected);

  // The next tag, or nothing at the end of the text.
  std::optional<XmlTag> Next();
  // An InputError naming the file and the line.
  [[noreturn]] void Fail(int line, const std::string& what) const;

 private:
  bool Skip(const std::string& start, const std::string& stop);
  XmlTag ReadTag();

  std::string text_;
  std::string file_;
  std::size_t pos_{0};
  int line_{1};
};

}  // namespace tandem
