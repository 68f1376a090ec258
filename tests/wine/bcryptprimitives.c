/* Test-only shim, never shipped in the FMU (FMI-NOTES.md, "A win64 binary from this Linux machine").
 * Rust's standard library on Windows draws random bytes (HashMap seeds) from ProcessPrng in
 * bcryptprimitives.dll, which Windows 10 and later have and wine 8.0 lacks. Placed beside the DLL under
 * test, this one answers ProcessPrng through RtlGenRandom (advapi32's SystemFunction036), so that the DLL
 * loads under wine.
 *   x86_64-w64-mingw32-gcc -shared -O1 -o bcryptprimitives.dll tests/wine/bcryptprimitives.c -ladvapi32
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
