# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build-proofs/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build-proofs/tests/test_fuzzy_slope_include-d203b74.cmake")
include("/work/main/build-proofs/tests/test_fuzzy_tuner_include-d203b74.cmake")
include("/work/main/build-proofs/tests/test_ipopt_problem_include-d203b74.cmake")
include("/work/main/build-proofs/tests/test_model_include-d203b74.cmake")
