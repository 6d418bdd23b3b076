#include "run_folder.h"

#include <cctype>

namespace shadecheck {

std::string safeName(const std::string& s) {
    std::string r = s;
    for (char& ch : r)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_')
            ch = '_';
    return r;
}

}  // namespace shadecheck
