/* The other spelling of stdafx.h (team sources use both; Linux file names are
 * case-sensitive). */
#include "stdafx.h"
