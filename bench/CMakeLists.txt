# Benchmarks: see bench/README or the README's Performance section.
