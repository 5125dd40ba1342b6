# Benchmarks: see bench/README.md (issue 7 adds the floor comparison).
