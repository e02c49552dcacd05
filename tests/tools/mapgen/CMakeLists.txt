# sil_mapgen (tools/mapgen, docs/mapgen.md): its unit tests, and every
# family's maps loaded by sil_run. Debian's interpreter, which has
# python3-yaml and python3-numpy (the python3 on PATH may not).
set(PYTHON /usr/bin/python3)
set(mapgen_dir ${PROJECT_SOURCE_DIR}/tools/mapgen)

add_test(NAME mapgen_unit
         COMMAND ${PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -v)
set_tests_properties(mapgen_unit PROPERTIES ENVIRONMENT "PYTHONPATH=${mapgen_dir}"
                     TIMEOUT 300)

add_test(NAME mapgen_maps_load_in_sil_run
         COMMAND ${PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_sil_run.py
                 $<TARGET_FILE:sil_run> ${mapgen_dir}/sil_mapgen
                 ${CMAKE_CURRENT_BINARY_DIR}/maps)
set_tests_properties(mapgen_maps_load_in_sil_run PROPERTIES LABELS no-sanitize
                     TIMEOUT 600)
