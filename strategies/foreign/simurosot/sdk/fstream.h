/* VC6's pre-standard <fstream.h>: the standard <fstream> (and <iostream>) with their
 * names in the global namespace, as old code expects (it writes ofstream, cout, endl
 * without std::). C++ only; in C it is empty.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_FSTREAM_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_FSTREAM_H_

#ifdef __cplusplus
#include <fstream>
#include <iostream>
using namespace std;
#endif

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_FSTREAM_H_ */
