# The simulator's shared header-only helpers (sil/common).
khepera_test(test_splitmix64 test_splitmix64.c)
target_include_directories(test_splitmix64 PRIVATE ${PROJECT_SOURCE_DIR}/sil)
khepera_c11(test_splitmix64)
