# The generated part of docs/configuration.md must match the built plugins' schemas.
add_test(NAME docs.configuration_matches_plugin_schemas
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DDOC=${PROJECT_SOURCE_DIR}/docs/configuration.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_schema_doc.cmake)

# No file cites a document outside the repository (docs/conventions.md holds the equations).
add_test(NAME docs.repository_is_self_contained
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.cmake)

# Defaults come from ParamSpec::default_value, listed in their own column, not in help texts.
add_test(NAME docs.schema_lists_defaults
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_schema_defaults.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/snippets.cmake)

# Every run.csv column the docs name exists in a run (and every cycle stage in summary.json).
add_test(NAME docs.columns_exist
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/columns -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_columns.cmake)
set_tests_properties(docs.columns_exist PROPERTIES TIMEOUT 120)
