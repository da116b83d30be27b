/* VC6's pre-standard <iostream.h>: the standard <iostream> with its names
 * in the global namespace, as old code expects (it writes ofstream, cout, endl
 * without std::). C++ only; in C it is empty.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_IOSTREAM_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_IOSTREAM_H_

#ifdef __cplusplus
#include <iostream>
using namespace std;
#endif

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_IOSTREAM_H_ */
