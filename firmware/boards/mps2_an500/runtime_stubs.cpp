// What -nostartfiles leaves out: crti/crtn's _init/_fini (called by
// __libc_init_array and exit) and crtbegin's __dso_handle (the key under which
// static destructors register with __cxa_atexit). Nothing to do in either.
extern "C" {
void _init() {}
void _fini() {}
void* __dso_handle = nullptr;
}
