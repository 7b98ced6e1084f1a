#include "src/core/worker_threads.hpp"

#include <mpfr.h>

#include <thread>
#include <vector>

namespace packoracle {

void run_worker_threads(int nthreads, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  for (int t = 1; t < nthreads; ++t)
    pool.emplace_back([&worker] {
      worker();
      mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
    });
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace packoracle
