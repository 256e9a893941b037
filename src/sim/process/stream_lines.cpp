#include "sim/process/stream_lines.h"

namespace tandem::sim {

StreamLines::StreamLines(std::ostream& stream, std::function<void(const std::string&)> sink)
    : stream_(stream), original_(stream.rdbuf(this)), sink_(std::move(sink)) {}

StreamLines::~StreamLines() {
  stream_.rdbuf(original_);
  if (!line_.empty()) sink_(line_);
}

StreamLines::int_type StreamLines::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  if (ch == '\n') {
    sink_(line_);
    line_.clear();
  } else {
    line_.push_back(ch);
  }
  return c;
}

std::streamsize StreamLines::xsputn(const char* text, std::streamsize count) {
  for (std::streamsize i = 0; i < count; ++i) overflow(traits_type::to_int_type(text[i]));
  return count;
}

}  // namespace tandem::sim
