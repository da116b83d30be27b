/* VC6's precompiled-header stub, as the AppWizard wrote it for SimuroSot team DLLs
 * (WIN32_LEAN_AND_MEAN, then <windows.h>): here the Windows names of windows.h beside
 * this file. Both spellings, stdafx.h and StdAfx.h, exist because team sources use
 * both and Linux file names are case-sensitive.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_STDAFX_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_STDAFX_H_

#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include "windows.h"

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_STDAFX_H_ */
