# Writes a libFuzzer dictionary (-dict=) from sources: every string literal that reads as a
# name ("shininess", "clamp_to_edge", "expected-fail"), which is how the parser and the
# reader spell every key and value they know, plus the syntax of the format.
#   cmake -DFORMAT=toml|json "-DSOURCES=a.cpp;b.cpp" -DOUTPUT=file.dict -P write_dictionary.cmake
set(names "")
foreach(source IN LISTS SOURCES)
    file(STRINGS ${source} lines)
    foreach(line IN LISTS lines)
        if(line MATCHES "^[ \t]*#")
            continue()  # #include "name.h"
        endif()
        string(REGEX MATCHALL "\"[A-Za-z_][A-Za-z0-9_.+-]*\"" literals "${line}")
        list(APPEND names ${literals})
    endforeach()
endforeach()
list(REMOVE_DUPLICATES names)
list(SORT names)

if(FORMAT STREQUAL "toml")
    set(text "# The case schema's names (case_parser.cpp and what it calls).\n")
    foreach(name IN LISTS names)
        string(APPEND text "${name}\n")
    endforeach()
    string(APPEND text "# TOML syntax.\n")
    foreach(token "=" "[" "]" "[[" "]]" "{" "}" "," "." "#" "\\\"" "'" "\\\"\\\"\\\"" "'''"
            "true" "false" "inf" "-inf" "nan" "+nan" "0x" "0o" "0b" "1e6" "1e300" "-0.0"
            "9223372036854775807" "1979-05-27T07:32:00Z" "\\\\u" "\\\\U" "\\x0d\\x0a")
        string(APPEND text "\"${token}\"\n")
    endforeach()
elseif(FORMAT STREQUAL "json")
    set(text "# The results.json schema's names (results_json.cpp and what it calls).\n")
    foreach(name IN LISTS names)
        string(REGEX REPLACE "^\"(.*)\"$" "\\1" bare "${name}")
        string(APPEND text "\"\\\"${bare}\\\"\"\n")
    endforeach()
    string(APPEND text "# JSON syntax.\n")
    foreach(token "{" "}" "[" "]" ":" "," "\\\"\\\"" "null" "true" "false" "-1" "1e300" "-0"
            "18446744073709551616" "\\\\u0000" "\\\\ud800")
        string(APPEND text "\"${token}\"\n")
    endforeach()
else()
    message(FATAL_ERROR "FORMAT must be toml or json")
endif()
file(WRITE ${OUTPUT} "${text}")
