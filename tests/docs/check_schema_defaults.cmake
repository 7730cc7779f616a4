# `mint plugins --schema` lists each default from its ParamSpec (the `default` column), and no
# help text repeats it: the default is written once.
execute_process(COMMAND ${MINT} plugins --schema OUTPUT_VARIABLE schema RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint plugins --schema failed (${rc})")
endif()
string(FIND "${schema}" "| key | type | required | default | unit | range | meaning |" header)
if(header LESS 0)
  message(FATAL_ERROR "no `default` column in:\n${schema}")
endif()
foreach(row
    "| `transport_delay_cycles` | integer | no | `2` | cycles | 1 to 100 |"
    "| `gain` | number | no | `1` | 1 (per cycle) | 0 to 1 |"
    "| `deadband_deg` | number list | no | `[0, 0]` | deg |"
    "| `square_cycles` | integer | no | `10` | cycles |"
    "| `sen_type` | string | no | `ImFree` |  |")
  string(FIND "${schema}" "${row}" at)
  if(at LESS 0)
    message(FATAL_ERROR "expected the row '${row}' in `mint plugins --schema`")
  endif()
endforeach()
string(REGEX MATCH "\\(default [^)]*\\)|; default [0-9]" repeated "${schema}")
if(repeated)
  message(FATAL_ERROR "a help text repeats its default ('${repeated}'): put it in ParamSpec::default_value")
endif()
message(STATUS "mint plugins --schema lists the defaults from the schema")
