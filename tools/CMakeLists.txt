# Command-line programs: luster-bench, luster-convert, luster-figures, luster-gloss-study.
add_subdirectory(convert)
add_subdirectory(bench)
add_subdirectory(figures)
add_subdirectory(gloss)
