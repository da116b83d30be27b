// The words for an exception that came out of a SimuroSot library's entry point, the
// same in-process and in pitchlab-team-host (header-only: the host links nothing of
// pitchlab):
//   "Strategy threw std::runtime_error: WHAT"
//   "Strategy threw an exception of type 'int' (not a std::exception)"
#pragma once

#include <cxxabi.h>

#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

namespace pitchlab::simurosot {

inline std::string DemangledTypeName(const char* name) {
  int status = 0;
  char* d = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  std::string out = status == 0 && d != nullptr ? d : name;
  std::free(d);
  return out;
}

// Call only inside a catch block: describes the exception being handled, thrown by the
// entry point `call`.
inline std::string CurrentExceptionMessage(const char* call) {
  try {
    throw;
  } catch (const std::exception& e) {
    return std::string(call) + " threw " + DemangledTypeName(typeid(e).name()) + ": " +
           e.what();
  } catch (...) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    return std::string(call) + " threw an exception of type '" +
           (t != nullptr ? DemangledTypeName(t->name()) : std::string("unknown")) +
           "' (not a std::exception)";
  }
}

}  // namespace pitchlab::simurosot
