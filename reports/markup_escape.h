// Escaping text for HTML and XML. Every string that comes from a case file or a driver (ids,
// summaries, reasons, renderer strings, messages) passes through here before it reaches a
// report, so that none can inject markup.
#pragma once

#include <string>
#include <string_view>

namespace shadecheck {

// Safe in element content and in quoted attribute values, in XML 1.0 and in HTML: & < > " '
// become character references, and what XML 1.0 cannot hold at all (invalid UTF-8, control
// characters other than tab, line feed and carriage return, U+FFFE and U+FFFF) becomes
// U+FFFD. Tab, line feed and carriage return become references too, so that an attribute
// keeps them (XML normalizes literal ones to spaces) and text content reads the same.
std::string escapeXml(std::string_view text);

// The same rules: what is safe in XML is safe in HTML.
inline std::string escapeHtml(std::string_view text) {
    return escapeXml(text);
}

// `text` as valid UTF-8: every byte that does not start a well-formed sequence (overlong
// forms, surrogates and code points past U+10FFFF included) becomes U+FFFD.
std::string validUtf8(std::string_view text);

// A relative path as a URL path: every byte other than ASCII letters, digits, "-._~/" is
// percent-encoded, so that "a b#c.png" stays a file name and "javascript:x" a relative path.
std::string urlPath(std::string_view path);

}  // namespace shadecheck
