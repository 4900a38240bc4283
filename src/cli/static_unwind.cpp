/// @file
/// Static executables: the start files' registration of every frame entry, left undone.
// Why: in a plain -static link, crtbeginT.o hands the whole .eh_frame to libgcc's
// __register_frame_info at start-up, and the unwinder searches registered entries before
// anything else: the first exception thrown (--help, --version, any error) then sorts all of
// them, about 4 ms for this binary. The linker sends those calls here instead
// (-Wl,--wrap=__register_frame_info and __deregister_frame_info, cmake/rotproof_static.cmake),
// so that nothing is registered and the unwinder finds each entry in the sorted table that
// -Wl,--eh-frame-hdr builds at link time, through dl_iterate_phdr, as it does in a static PIE.
// Linked into the static executables that take rotproof_allocator (rotproof and the test
// programs); tests/cli checks that errors, --help and --version still exit as documented.
extern "C" {
// NOLINTNEXTLINE(bugprone-reserved-identifier,readability-identifier-naming): names the linker asks for
void __wrap___register_frame_info(const void* /*begin*/, void* /*object*/) {}
// NOLINTNEXTLINE(bugprone-reserved-identifier,readability-identifier-naming)
void* __wrap___deregister_frame_info(const void* /*begin*/) { return nullptr; }
}
