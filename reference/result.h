// Errors are returned, never thrown across module boundaries, and library code never exits.
// One shape everywhere: an Error (a message and, where it has one, the place in a file it is
// about), carried by Result<T> for a value or by Result<void> for an action.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace shadecheck {

// A place in a text file: 1-based line and column; 0 where unknown (the whole file).
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

struct Error {
    Error(std::string what) : message(std::move(what)) {}
    Error(std::string what, SourceLocation where)
        : message(std::move(what)), location(std::move(where)) {}

    std::string message;                     // what is wrong, without the place
    std::optional<SourceLocation> location;  // the file (and line, column) it is about
    // The other problems found in the same pass (a case file reports every bad key at once).
    std::vector<Error> further;
};

// "file:line:col: message", "file: message" or "message" (one line each for the further
// problems): how the terminal and the report show an Error.
inline std::string formatError(const Error& e) {
    std::string text = e.message;
    if (e.location) {
        std::string where = e.location->file;
        if (e.location->line > 0) {
            where += ":" + std::to_string(e.location->line);
            if (e.location->column > 0) where += ":" + std::to_string(e.location->column);
        }
        text = where + ": " + text;
    }
    for (const Error& f : e.further) text += "\n" + formatError(f);
    return text;
}

// A value or the reason there is none.
template <class T>
class Result {
  public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }
    T& value() { return std::get<T>(state_); }
    const T& value() const { return std::get<T>(state_); }
    T& operator*() { return value(); }
    const T& operator*() const { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    const Error& error() const { return std::get<Error>(state_); }

  private:
    std::variant<T, Error> state_;
};

// An action that succeeded (`return {};`) or the reason it did not.
template <>
class Result<void> {
  public:
    Result() = default;
    Result(Error error) : error_(std::move(error)) {}

    bool ok() const { return !error_; }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return *error_; }

  private:
    std::optional<Error> error_;
};

}  // namespace shadecheck
