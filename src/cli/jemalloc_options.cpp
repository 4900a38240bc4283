/// @file
/// jemalloc's options, read at its start-up: transparent huge pages, one arena, no oversize arena, no purging.
// Why: on the reference machine a page fault costs microseconds (a paravirtualised guest), and
// a step-15 run touches about 90 MB; 2 MB pages cut its faults from 24,000 to 2,000 and its
// time by half or more (tests/bench/README.md). Linked only into the static executables
// (cmake/rotproof_static.cmake); the sanitizer builds keep their own allocator. One arena,
// because jemalloc's default of several per core made multi-threaded validate slower than
// glibc (243 MB: 0.59 s against 0.42 s; one arena: 0.37 s) and gained prove and table nothing.
// No oversize arena (oversize_threshold:0): by default blocks of 8 MB and more (the step-15
// grid, table and output text) come from an arena of their own whose pages were faulted in
// 4 KB at a time; `perf stat -e page-faults` on prove --step 15: 1,160 -> 720.
// No purging of freed pages (dirty_decay_ms:-1, muzzy_decay_ms:-1): a worker of
// --convention all frees one convention's memory and fills it again with the next, and
// jemalloc's gradual decay (it starts purging at once, not after the 10 s) handed much of it
// back, so that the next convention faulted and zeroed it again: prove --convention all
// --step 15, 9,154 -> 1,466 page faults, 0.96 -> 0.76 s; table 0.51 -> 0.45 s. rotproof's runs
// are short, so keeping their peak until exit costs nothing.
// jemalloc declares it `const char *malloc_conf` (weak, empty by default) and looks it up by name.
extern "C" const char* malloc_conf;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
const char* malloc_conf = "thp:always,metadata_thp:always,narenas:1,oversize_threshold:0,dirty_decay_ms:-1,muzzy_decay_ms:-1";
