#include "backend_list.h"

#include <algorithm>

namespace shadecheck {

namespace {

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::string item;
    for (char ch : s + ",") {
        if (ch != ',') {
            item += ch;
            continue;
        }
        if (!item.empty()) out.push_back(item);
        item.clear();
    }
    return out;
}

// A name pattern with one '*' standing for any run of characters ("vk-*").
bool matches(const std::string& pattern, const std::string& name) {
    std::size_t star = pattern.find('*');
    if (star == std::string::npos) return pattern == name;
    std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
    return name.size() >= head.size() + tail.size() && name.starts_with(head) &&
           name.ends_with(tail);
}

}  // namespace

Result<std::vector<std::string>> backendList(const std::string& arg,
                                             const std::vector<std::string>& known) {
    std::vector<std::string> names, namedBy;
    auto add = [&](const std::string& name, const std::string& item) -> Result<void> {
        auto seen = std::find(names.begin(), names.end(), name);
        if (seen != names.end())
            return Error{"--backends names " + name + " twice (by '" +
                         namedBy[static_cast<std::size_t>(seen - names.begin())] + "' and '" +
                         item + "')"};
        names.push_back(name);
        namedBy.push_back(item);
        return {};
    };
    for (const std::string& n : splitList(arg)) {
        if (n == "all" || n.find('*') != std::string::npos) {
            bool any = false;
            for (const std::string& k : known)
                if (n == "all" ? k != "reference" && k != "analytic" : matches(n, k)) {
                    if (Result<void> added = add(k, n); !added) return added.error();
                    any = true;
                }
            if (!any && n != "all")
                return Error{"--backends " + n + " matches no backend this build knows"};
            continue;
        }
        if (std::find(known.begin(), known.end(), n) == known.end()) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            return Error{"unknown backend '" + n + "' (known: " + list + ", all)"};
        }
        if (Result<void> added = add(n, n); !added) return added.error();
    }
    if (names.empty()) return Error{"--backends names no backend"};
    return names;
}

}  // namespace shadecheck
