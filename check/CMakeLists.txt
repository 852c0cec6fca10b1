# The certificate checker (check/README.md): re-verifies proof logs on Arb ball arithmetic (FLINT's arb,
# Debian libflint-arb-dev), with the templated model, controller and closed loop, without the
# branch-and-bound or its interval type.
find_path(AFSMC_ARB_INCLUDE arb.h PATH_SUFFIXES flint REQUIRED)
find_library(AFSMC_ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(AFSMC_FLINT_LIBRARY NAMES flint REQUIRED)
find_library(AFSMC_GMP_LIBRARY NAMES gmp REQUIRED)    # Arb's inline functions call GMP and MPFR directly
find_library(AFSMC_MPFR_LIBRARY NAMES mpfr REQUIRED)
add_library(afsmc_check STATIC ball.cpp definitions.cpp verify_run.cpp rules.cpp checker.cpp)
target_include_directories(afsmc_check SYSTEM PUBLIC ${AFSMC_ARB_INCLUDE})
target_link_libraries(afsmc_check PUBLIC afsmc_proofs afsmc_study ${AFSMC_ARB_LIBRARY} ${AFSMC_FLINT_LIBRARY} ${AFSMC_MPFR_LIBRARY}
                      ${AFSMC_GMP_LIBRARY})
