# Markdown stability report and the gate (issue 7).
add_library(afsmc_reports INTERFACE)
target_link_libraries(afsmc_reports INTERFACE afsmc_common)
