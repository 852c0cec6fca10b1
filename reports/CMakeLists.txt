# The stability report: Markdown, figures, CSV and results.json rendered from a campaign's results and the
# gate's verdict on them. Computes nothing.
add_library(afsmc_reports STATIC
  markdown.cpp markdown_blocks.cpp report_sections_checks.cpp report_sections_runs.cpp report_section_certificates.cpp
  report_section_assumptions.cpp errata.cpp traceability.cpp figures.cpp svg_plot.cpp
  tuning_text.cpp sensitivity_text.cpp results_json.cpp committed_report.cpp)
target_link_libraries(afsmc_reports PUBLIC afsmc_campaign afsmc_gate)
