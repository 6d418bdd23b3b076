#include "terminal_text.h"

#include <cstdint>

namespace shadecheck {

namespace {

void appendEscaped(std::string& out, unsigned char byte) {
    constexpr char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 0xf];
}

// The length of the UTF-8 sequence that starts text[i] (RFC 3629: no overlong form, no
// surrogate, nothing above U+10FFFF), or 0 where it is not one; its code point in `cp`.
std::size_t utf8Sequence(std::string_view text, std::size_t i, std::uint32_t& cp) {
    auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    unsigned char lead = byte(i);
    std::size_t length = lead >= 0xf0 ? 4 : lead >= 0xe0 ? 3 : lead >= 0xc0 ? 2 : 0;
    if (length == 0 || lead > 0xf4 || i + length > text.size()) return 0;
    cp = lead & (0x7fu >> length);
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xc0) != 0x80) return 0;
        cp = (cp << 6) | (byte(i + k) & 0x3fu);
    }
    constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kSmallest[length] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
    return length;
}

}  // namespace

std::string terminalSafe(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        auto byte = static_cast<unsigned char>(text[i]);
        if (byte < 0x80) {
            if (byte < 0x20 || byte == 0x7f)
                appendEscaped(out, byte);
            else
                out += text[i];
            ++i;
            continue;
        }
        std::uint32_t cp = 0;
        std::size_t length = utf8Sequence(text, i, cp);
        if (length == 0 || cp <= 0x9f) {
            // Not UTF-8, or a C1 control: each of its bytes escaped.
            std::size_t n = length == 0 ? 1 : length;
            for (std::size_t k = 0; k < n; ++k)
                appendEscaped(out, static_cast<unsigned char>(text[i + k]));
            i += n;
            continue;
        }
        out.append(text.substr(i, length));
        i += length;
    }
    return out;
}

TerminalSafeBuffer::~TerminalSafeBuffer() {
    sync();
}

void TerminalSafeBuffer::flushLine() {
    std::string safe = terminalSafe(line_);
    target_.sputn(safe.data(), static_cast<std::streamsize>(safe.size()));
    line_.clear();
}

TerminalSafeBuffer::int_type TerminalSafeBuffer::overflow(int_type ch) {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    char c = traits_type::to_char_type(ch);
    xsputn(&c, 1);
    return ch;
}

std::streamsize TerminalSafeBuffer::xsputn(const char* s, std::streamsize n) {
    for (std::streamsize k = 0; k < n; ++k) {
        if (s[k] != '\n') {
            line_ += s[k];
            continue;
        }
        flushLine();
        target_.sputc('\n');
    }
    return n;
}

int TerminalSafeBuffer::sync() {
    // A partial line goes out too: a UTF-8 sequence is never split across a write in
    // practice (each message is one insertion), and a split one is only escaped, not lost.
    if (!line_.empty()) flushLine();
    return target_.pubsync();
}

}  // namespace shadecheck
