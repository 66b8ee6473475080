/*
 * Test-only: ProcessPrng for Wine 8.0 (Debian 12's), whose bcryptprimitives.dll lacks it
 * (Wine adds it in 8.13). Rust's standard library on Windows draws its random seeds from it, so
 * without it the FMU's DLL does not load under that Wine. tests/python/test_platforms.py builds
 * this next to the harness and tells Wine to prefer it; it never goes into an FMU, and Windows
 * itself has ProcessPrng since Windows 8.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T size) {
    while (size > 0) {
        ULONG chunk = size > 0x40000000 ? 0x40000000 : (ULONG)size;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) return FALSE;
        data += chunk;
        size -= chunk;
    }
    return TRUE;
}
