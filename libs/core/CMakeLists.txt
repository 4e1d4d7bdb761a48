# The foundation below every other library: the Error type and its two tiers, atomic file writing.
# No dependencies but the standard library and Eigen (headers only, for the JSON number arrays).
motid_add_library(core
  SOURCES src/atomic_file.cc src/format.cc src/json_writer.cc src/progress.cc
          src/text_file.cc
  PUBLIC_DEPS Eigen3::Eigen)

if(MOTID_BUILD_TESTS)
  motid_add_test(core_test
    SOURCES tests/atomic_file_test.cc tests/error_test.cc tests/json_writer_test.cc
            tests/progress_test.cc
    DEPS motid::core)
endif()
