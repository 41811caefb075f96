# render/reports: figures, HTML and the per-run report. The room's target is
# rowsim_reports (run/); plot and html are its parts.
add_subdirectory(plot)
add_subdirectory(html)
add_subdirectory(run)
