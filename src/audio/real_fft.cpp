#include "dancepro/audio/real_fft.hpp"

#include <fftw3.h>

#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace dancepro::audio {
namespace {

// The process's plans, one per (size, direction), made on first use and kept until exit: plans
// are FFTW's own kind of cache, and making them is the only step of FFTW that is not thread-safe.
class PlanCache {
 public:
  static PlanCache& instance() {
    static PlanCache cache;
    return cache;
  }

  fftw_plan get(int size, bool forward) {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto [it, inserted] = plans_.try_emplace({size, forward}, nullptr);
    if (inserted) {
      // Plan on scratch buffers of the alignment fftw_malloc gives; every RealFft allocates its
      // buffers the same way, which is what new-array execution requires.
      double* real = fftw_alloc_real(static_cast<std::size_t>(size));
      fftw_complex* complex = fftw_alloc_complex(static_cast<std::size_t>(size / 2 + 1));
      it->second = forward ? fftw_plan_dft_r2c_1d(size, real, complex, FFTW_ESTIMATE)
                           : fftw_plan_dft_c2r_1d(size, complex, real, FFTW_ESTIMATE);
      fftw_free(real);
      fftw_free(complex);
      if (!it->second) {
        plans_.erase(it);
        throw std::runtime_error("FFTW could not plan a real transform of size " +
                                 std::to_string(size));
      }
    }
    return it->second;
  }

  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;

 private:
  PlanCache() = default;
  ~PlanCache() {
    for (auto& entry : plans_) fftw_destroy_plan(entry.second);
  }

  std::mutex mutex_;
  std::map<std::pair<int, bool>, fftw_plan> plans_;
};

}  // namespace

RealFft::RealFft(int size)
    : size_(size),
      signal_(nullptr),
      spectrum_(nullptr),
      forward_plan_(nullptr),
      inverse_plan_(nullptr) {
  if (size < 1) throw std::invalid_argument("RealFft: size must be at least 1");
  forward_plan_ = PlanCache::instance().get(size, true);
  inverse_plan_ = PlanCache::instance().get(size, false);
  signal_ = fftw_alloc_real(static_cast<std::size_t>(size));
  spectrum_ = reinterpret_cast<std::complex<double>*>(
      fftw_alloc_complex(static_cast<std::size_t>(bins())));
  if (!signal_ || !spectrum_) {
    fftw_free(signal_);
    fftw_free(spectrum_);
    throw std::bad_alloc();
  }
}

RealFft::~RealFft() {
  fftw_free(signal_);
  fftw_free(spectrum_);
}

void RealFft::forward() {
  // std::complex<double> and fftw_complex (double[2]) have the same layout (FFTW manual §4.1.1).
  fftw_execute_dft_r2c(forward_plan_, signal_, reinterpret_cast<fftw_complex*>(spectrum_));
}

void RealFft::inverse() {
  fftw_execute_dft_c2r(inverse_plan_, reinterpret_cast<fftw_complex*>(spectrum_), signal_);
}

}  // namespace dancepro::audio
