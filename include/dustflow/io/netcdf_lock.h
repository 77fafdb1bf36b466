#pragma once
// The netCDF-C library (Debian's build) is not thread-safe, even on different files: every
// call into it in the process holds this lock, so that the worker threads of one command and
// concurrent commands of the Python package (two threads calling dustflow.run) never call it at
// once. Recursive: a locked reader may call another locked function.
#include <mutex>

namespace dustflow {

/// The process's one lock around the netCDF library.
std::recursive_mutex& netcdfMutex();

/// Holds netcdfMutex() for its scope.
class NetcdfLock {
 public:
  NetcdfLock() : lock_(netcdfMutex()) {}

 private:
  std::lock_guard<std::recursive_mutex> lock_;
};

}  // namespace dustflow
