// stdafx.h : include file for standard system include files,
//  or project specific include files that are used frequently, but
//      are changed infrequently
//

#if !defined(AFX_STDAFX_H__5F1AB2D3_0C1A_4A3B_9E2B_1D2C3B4A5E6F__INCLUDED_)
#define AFX_STDAFX_H__5F1AB2D3_0C1A_4A3B_9E2B_1D2C3B4A5E6F__INCLUDED_

#if _MSC_VER > 1000
#pragma once
#endif // _MSC_VER > 1000

// Insert your headers here
#define WIN32_LEAN_AND_MEAN		// Exclude rarely-used stuff from Windows headers

#include <windows.h>

#endif // !defined(AFX_STDAFX_H__5F1AB2D3_0C1A_4A3B_9E2B_1D2C3B4A5E6F__INCLUDED_)
