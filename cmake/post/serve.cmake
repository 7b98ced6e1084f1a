# issue #9: `packoracle serve` (docs/serve.md), shards / merge / Dask (docs/distributed.md).
# Clients and load test use /usr/bin/python3 (Debian's, with dask/distributed) and bash only.
if(BUILD_TESTING)
  set(_po_fix ${CMAKE_SOURCE_DIR}/tests/fixtures)
  add_test(NAME serve.identity COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/serve/test_serve_identity.py
           $<TARGET_FILE:packoracle> ${_po_fix})
  add_test(NAME serve.limits COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/serve/test_serve_limits.py
           $<TARGET_FILE:packoracle> ${_po_fix})
  add_test(NAME serve.shell_client COMMAND bash ${CMAKE_SOURCE_DIR}/tests/serve/shell_client.sh $<TARGET_FILE:packoracle> ${_po_fix})
  # PACKORACLE_SERVE_LOAD_N: requests of the load test (docs/serve.md has the 10^4 run's figures)
  if(NOT DEFINED PACKORACLE_SERVE_LOAD_N)
    set(PACKORACLE_SERVE_LOAD_N 1500)
  endif()
  add_test(NAME serve.load COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/serve/load_test.py
           $<TARGET_FILE:packoracle> ${_po_fix} ${PACKORACLE_SERVE_LOAD_N})
  add_test(NAME distributed.shards COMMAND bash ${CMAKE_SOURCE_DIR}/tests/distributed/test_shards.sh
           $<TARGET_FILE:packoracle> ${PACKORACLE_DATA_DEFAULT})
  add_test(NAME python.dask COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/test_dask.py
           $<TARGET_FILE:packoracle> ${PACKORACLE_DATA_DEFAULT})
  set_tests_properties(serve.identity serve.limits serve.shell_client serve.load distributed.shards python.dask PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
