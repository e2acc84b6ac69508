# Command-line programs: luster-bench, luster-convert.
add_subdirectory(convert)
add_subdirectory(bench)
add_subdirectory(figures)
