// The one way packoracle runs work on several threads (certify --batch, certify3d pairs, nest starts):
// `worker` runs on the calling thread and on nthreads − 1 new threads, which are joined before return.
// Each new thread frees its MPFR caches before it ends (the rotation enclosures' mpfr_cos/sin leave
// thread-local constant caches that LeakSanitizer reports otherwise; issue #13).
#pragma once
#include <functional>

namespace packoracle {

void run_worker_threads(int nthreads, const std::function<void()>& worker);

}  // namespace packoracle
