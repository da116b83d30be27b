/* The Windows names that old SimuroSot strategies use, for building them as Linux shared
 * libraries: with this folder on the include path, `#include <windows.h>` (and
 * "stdafx.h", which includes it) finds this file. Plain C (also valid C++). On Windows
 * it includes the real <windows.h> and does nothing else.
 *
 * What it provides off Windows:
 *   BOOL, TRUE, FALSE, BYTE, WORD, DWORD, UINT, LONG, HANDLE, HMODULE, HINSTANCE, LPVOID,
 *   LPSTR, LPCSTR                         the types, with Windows' sizes
 *   APIENTRY, WINAPI, CALLBACK, __stdcall, __cdecl
 *                                         calling-convention markers (empty on x86-64)
 *   __declspec(dllexport)                 exports the symbol (simurosot_declspec.h);
 *   __declspec(dllimport), other uses     nothing
 *   DLL_PROCESS_ATTACH ... DLL_THREAD_DETACH  the DllMain reasons
 *   SIMUROSOT_DECLARE_DLLMAIN             DllMain's prototype, for code that wants it
 * so that `BOOL APIENTRY DllMain(HANDLE hModule, DWORD reason, LPVOID reserved)` and
 * `extern "C" __declspec(dllexport) void Strategy(Environment*)` compile as they are.
 * pitchlab never calls DllMain (Linux has no such hook; the sample strategy's DllMain
 * does nothing); do any set-up in Create.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_WINDOWS_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_WINDOWS_H_

#if defined(_WIN32)
#include <windows.h>
#else

#include <stdint.h>

#include "simurosot_declspec.h"

typedef int BOOL;
typedef uint8_t BYTE;
typedef uint16_t WORD;
typedef uint32_t DWORD; /* 32 bits, as on Windows (not unsigned long, 64 bits here) */
typedef unsigned int UINT;
typedef int32_t LONG;
typedef void* HANDLE;
typedef void* HMODULE;
typedef void* HINSTANCE;
typedef void* LPVOID;
typedef char* LPSTR;
typedef const char* LPCSTR;

#ifndef TRUE
#define TRUE 1
#endif
#ifndef FALSE
#define FALSE 0
#endif

#define APIENTRY
#define WINAPI
#define CALLBACK

#define DLL_PROCESS_DETACH 0
#define DLL_PROCESS_ATTACH 1
#define DLL_THREAD_ATTACH 2
#define DLL_THREAD_DETACH 3

#ifdef __cplusplus
#define SIMUROSOT_DECLARE_DLLMAIN \
  extern "C" BOOL APIENTRY DllMain(HANDLE hModule, DWORD reason, LPVOID reserved)
#else
#define SIMUROSOT_DECLARE_DLLMAIN \
  BOOL APIENTRY DllMain(HANDLE hModule, DWORD reason, LPVOID reserved)
#endif

#endif /* !_WIN32 */

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_WINDOWS_H_ */
