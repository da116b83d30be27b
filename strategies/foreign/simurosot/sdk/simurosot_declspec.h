/* MSVC's __declspec and calling-convention keywords for g++ and gcc, so that old team
 * sources compile unchanged on Linux (included by windows.h and Strategy.h here):
 *   __declspec(dllexport)            exports the symbol (default visibility)
 *   __declspec(dllimport), naked, selectany   nothing
 *   __declspec(noreturn)             __attribute__((noreturn))
 *   __stdcall, __cdecl, __fastcall   nothing (x86-64 has one calling convention)
 * On Windows it does nothing.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_DECLSPEC_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_DECLSPEC_H_

#if !defined(_WIN32)

#ifndef __stdcall
#define __stdcall
#endif
#ifndef __cdecl
#define __cdecl
#endif
#ifndef __fastcall
#define __fastcall
#endif

/* __declspec(dllexport) -> SIMUROSOT_DECLSPEC_dllexport -> default visibility. */
#ifndef __declspec
#define __declspec(what) SIMUROSOT_DECLSPEC_##what
#endif
#if defined(__GNUC__)
#define SIMUROSOT_DECLSPEC_dllexport __attribute__((visibility("default")))
#define SIMUROSOT_DECLSPEC_noreturn __attribute__((noreturn))
#else
#define SIMUROSOT_DECLSPEC_dllexport
#define SIMUROSOT_DECLSPEC_noreturn
#endif
#define SIMUROSOT_DECLSPEC_dllimport
#define SIMUROSOT_DECLSPEC_naked
#define SIMUROSOT_DECLSPEC_selectany

#endif /* !_WIN32 */

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_DECLSPEC_H_ */
