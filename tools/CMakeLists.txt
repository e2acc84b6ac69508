# Command-line programs: luster-bench, luster-convert.
