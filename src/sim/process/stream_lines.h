#pragma once

#include <functional>
#include <ostream>
#include <streambuf>
#include <string>

namespace tandem::sim {

// While it lives, what is written to `stream` (std::cerr) goes to `sink`
// one complete line at a time, without its newline; a last partial line is
// handed over when it ends. The stream's own buffer is restored then.
class StreamLines : private std::streambuf {
 public:
  StreamLines(std::ostream& stream, std::function<void(const std::string&)> sink);
  ~StreamLines() override;
  StreamLines(const StreamLines&) = delete;
  StreamLines& operator=(const StreamLines&) = delete;

 private:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* text, std::streamsize count) override;

  std::ostream& stream_;
  std::streambuf* original_;
  std::function<void(const std::string&)> sink_;
  std::string line_;
};

}  // namespace tandem::sim
