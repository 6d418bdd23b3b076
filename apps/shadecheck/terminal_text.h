// Text from case files, results and drivers made safe to print on a terminal: a control
// character in a case id, file name, key or driver string would otherwise reach the
// terminal as a command (ESC [ 2 J clears it). The HTML, XML and JSON writers escape for
// their own formats; this is for what goes to stdout and stderr.
#pragma once

#include <streambuf>
#include <string>
#include <string_view>

namespace shadecheck {

// `text` with every C0 control (U+0000..U+001F, line feed and tab included), DEL and C1
// control (U+0080..U+009F, in UTF-8 or as a lone byte) written as \xNN, and every byte
// that is not part of valid UTF-8 as \xNN. Everything else, UTF-8 letters included, is
// kept as it is.
std::string terminalSafe(std::string_view text);

// A stream buffer that passes what is written through terminalSafe, line by line, to
// `target`, keeping the line feeds. For a stream such as stderr that carries only lines
// of text (error messages), never terminal commands of its own.
class TerminalSafeBuffer : public std::streambuf {
  public:
    explicit TerminalSafeBuffer(std::streambuf& target) : target_(target) {}
    ~TerminalSafeBuffer() override;

  protected:
    int_type overflow(int_type ch) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;
    int sync() override;

  private:
    // Writes the pending line (without its line feed) escaped.
    void flushLine();

    std::streambuf& target_;
    std::string line_;
};

}  // namespace shadecheck
