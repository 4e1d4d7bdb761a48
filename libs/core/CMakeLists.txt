# The foundation below every other library: the Error type and its two tiers, atomic file writing.
# No dependencies but the standard library.
motid_add_library(core
  SOURCES src/atomic_file.cc src/format.cc src/text_file.cc)

if(MOTID_BUILD_TESTS)
  motid_add_test(core_test
    SOURCES tests/atomic_file_test.cc tests/error_test.cc
    DEPS motid::core)
endif()
