/// @file
/// jemalloc's options, which it reads from this variable at start-up.
// Why jemalloc with these options: rotproof runs one question per process and touches tens of
// megabytes at once, so page faults are much of its time. Transparent huge pages and keeping
// freed pages (no decay: a --convention all worker refills the same memory convention after
// convention) avoid most of them; one arena, because several made multi-threaded validate slower
// than glibc; no oversize arena, whose pages were faulted 4 KB at a time. The measurements are
// in tests/bench/README.md (about 10 % on prove and table --convention all at step 15).
// jemalloc declares it `const char *malloc_conf` (weak, empty by default) and looks it up by name.
extern "C" const char* malloc_conf;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
const char* malloc_conf = "thp:always,metadata_thp:always,narenas:1,oversize_threshold:0,dirty_decay_ms:-1,muzzy_decay_ms:-1";
