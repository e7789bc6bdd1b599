# Microbenchmarks (Google Benchmark): added with the solver family.
