/* A stand-in bcryptprimitives.dll for running the win64 FMU under Wine 8, which lacks it: Rust's
 * standard library imports ProcessPrng from it on Windows 10 and later (it seeds HashMap keys).
 * Used by `make test-platforms` only, placed beside the test driver; a real Windows has the
 * system DLL, and the FMU does not ship this. ProcessPrng fills the buffer from RtlGenRandom
 * (advapi32's SystemFunction036), which Wine has. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
