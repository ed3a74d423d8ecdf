// The executables allocate through jemalloc on transparent huge pages. Fresh 4 KiB pages cost
// this machine's (virtualised) kernel a fault each: on the 1.25M-face `bfree param` run the
// process took 16.3 s with glibc's malloc and 10.9 s with this. Retained extents also let the
// next stage reuse memory without new faults. The core library leaves the allocator to its user.
// jemalloc reads this documented global at start-up (weak in libjemalloc, ours wins).
extern "C" {
const char* malloc_conf = "thp:always,metadata_thp:auto";
}
