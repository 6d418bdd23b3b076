// Reading one TOML table against a schema, with every problem reported as an Error at its
// file, line and column: the parser's vocabulary for cases (case_parser.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "case_limits.h"
#include "result.h"
#include "vec.h"

namespace shadecheck {

// Walks one table: every key must be read exactly once by the schema, or it is reported as
// unknown (or as unused, where the schema knows why).
class TableReader {
  public:
    TableReader(const toml::table& table, std::string context, std::vector<Error>& errors,
                const std::string& path)
        : table_(table), context_(std::move(context)), errors_(errors), path_(path) {}

    ~TableReader() = default;
    TableReader(const TableReader&) = delete;
    TableReader& operator=(const TableReader&) = delete;

    bool has(const std::string& key) const { return table_.contains(key); }
    const toml::node* node(const std::string& key) {
        used_.insert(key);
        return table_.get(key);
    }

    SourceLocation location(const toml::source_region& where) const {
        return {path_, static_cast<int>(where.begin.line), static_cast<int>(where.begin.column)};
    }
    void error(const toml::source_region& where, const std::string& message) {
        errors_.push_back(Error{message, location(where)});
    }
    void error(const std::string& key, const std::string& message) {
        const toml::node* n = table_.get(key);
        error(n ? n->source() : table_.source(), message);
    }
    std::string where(const std::string& key) const {
        return context_.empty() ? key : context_ + "." + key;
    }

    // A number (integer or float) in [lo, hi]; `what` explains the range in messages.
    void number(const std::string& key, double& out, double lo, double hi,
                const std::string& rangeText) {
        const toml::node* n = node(key);
        if (!n) return;
        std::optional<double> v =
            n->is_integer() ? std::optional<double>(static_cast<double>(*n->value<std::int64_t>()))
                            : n->value_exact<double>();
        if (!v) return error(n->source(), "'" + where(key) + "' must be a number");
        if (!(*v >= lo && *v <= hi) || !std::isfinite(*v))
            return error(n->source(),
                         "'" + where(key) + "' = " + format(*v) + " is out of range: " + rangeText);
        out = *v;
    }
    void integer(const std::string& key, int& out, int lo, int hi) {
        const toml::node* n = node(key);
        if (!n) return;
        auto v = n->value_exact<std::int64_t>();
        if (!v) return error(n->source(), "'" + where(key) + "' must be an integer");
        if (*v < lo || *v > hi)
            return error(n->source(), "'" + where(key) + "' = " + std::to_string(*v) +
                                          " is out of range: it must be in [" + std::to_string(lo) +
                                          ", " + std::to_string(hi) + "]");
        out = static_cast<int>(*v);
    }
    void boolean(const std::string& key, bool& out) {
        const toml::node* n = node(key);
        if (!n) return;
        auto v = n->value_exact<bool>();
        if (!v) return error(n->source(), "'" + where(key) + "' must be true or false");
        out = *v;
    }
    void string(const std::string& key, std::string& out) {
        const toml::node* n = node(key);
        if (!n) return;
        auto v = n->value_exact<std::string>();
        if (!v) return error(n->source(), "'" + where(key) + "' must be a string");
        out = *v;
    }
    // One of a closed set of names.
    template <class E>
    void choice(const std::string& key, E& out,
                const std::vector<std::pair<std::string, E>>& names) {
        const toml::node* n = node(key);
        if (!n) return;
        auto v = n->value_exact<std::string>();
        std::string list;
        for (const auto& [name, value] : names)
            list += (list.empty() ? "" : ", ") + ("\"" + name + "\"");
        if (v)
            for (const auto& [name, value] : names)
                if (*v == name) {
                    out = value;
                    return;
                }
        error(n->source(), "'" + where(key) + "' must be one of " + list);
    }
    // An array of `count` numbers (or, with an alternativeCount other than 0, that many),
    // each in [lo, hi].
    bool numbers(const std::string& key, std::vector<double>& out, std::size_t count,
                 std::size_t alternativeCount = 0, double lo = -kMaxMagnitude,
                 double hi = kMaxMagnitude) {
        const toml::node* n = node(key);
        if (!n) return false;
        const toml::array* a = n->as_array();
        std::string expected = std::to_string(count) +
                               (alternativeCount ? " or " + std::to_string(alternativeCount) : "");
        const bool sized =
            a && (a->size() == count || (alternativeCount != 0 && a->size() == alternativeCount));
        if (!sized) {
            error(n->source(), "'" + where(key) + "' must be an array of " + expected + " numbers");
            return false;
        }
        out.clear();
        for (const toml::node& e : *a) {
            std::optional<double> v =
                e.is_integer()
                    ? std::optional<double>(static_cast<double>(*e.value<std::int64_t>()))
                    : e.value_exact<double>();
            if (!v || !std::isfinite(*v)) {
                error(e.source(), "'" + where(key) + "' must hold numbers only");
                return false;
            }
            if (*v < lo || *v > hi) {
                error(e.source(), "'" + where(key) + "' holds " + format(*v) +
                                      ", out of range: each must be in [" + format(lo) + ", " +
                                      format(hi) + "]");
                return false;
            }
            out.push_back(*v);
        }
        return true;
    }
    void vec3(const std::string& key, Vec3d& out) {
        std::vector<double> v;
        if (numbers(key, v, 3)) out = {v[0], v[1], v[2]};
    }
    void vec4(const std::string& key, Vec4d& out) {
        std::vector<double> v;
        if (numbers(key, v, 4)) out = {v[0], v[1], v[2], v[3]};
    }
    // RGB or RGBA; a missing alpha is 1.
    void color(const std::string& key, Vec4d& out) {
        std::vector<double> v;
        if (numbers(key, v, 4, 3)) out = {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
    }
    // A sub-table, or nullptr (with an error if the key holds something else).
    const toml::table* table(const std::string& key) {
        const toml::node* n = node(key);
        if (!n) return nullptr;
        if (!n->is_table()) error(n->source(), "'" + where(key) + "' must be a table");
        return n->as_table();
    }
    const toml::array* arrayOfTables(const std::string& key) {
        const toml::node* n = node(key);
        if (!n) return nullptr;
        if (!n->is_array_of_tables()) {
            error(n->source(),
                  "'" + where(key) + "' must be an array of tables ([[" + where(key) + "]])");
            return nullptr;
        }
        return n->as_array();
    }

    // Keys that are valid in general but mean nothing here, with the reason.
    void unused(const std::string& key, const std::string& why) {
        if (has(key) && !used_.count(key)) {
            used_.insert(key);
            error(key, "'" + where(key) + "' is unused: " + why);
        }
    }
    // Reports every key not read.
    void finish() {
        for (const auto& [key, value] : table_)
            if (!used_.count(std::string(key.str())))
                error(key.source(), "unknown key '" + where(std::string(key.str())) + "'");
    }

    const std::string& path() const { return path_; }
    std::vector<Error>& errors() { return errors_; }

  private:
    static std::string format(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }

    const toml::table& table_;
    std::string context_;
    std::vector<Error>& errors_;
    const std::string& path_;
    std::set<std::string> used_;
};

}  // namespace shadecheck
