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

// The process's plans, one per (size, kind), made on first use and kept until exit: plans are
// FFTW's own kind of cache, and making them is the only step of FFTW that is not thread-safe.
class PlanCache {
 public:
  enum class Kind { RealForward, RealInverse, ComplexFloatForward };

  static PlanCache& instance() {
    static PlanCache cache;
    return cache;
  }

  fftw_plan real(int size, bool forward) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Kind kind = forward ? Kind::RealForward : Kind::RealInverse;
    auto [it, inserted] = double_plans_.try_emplace({size, kind}, nullptr);
    if (inserted) {
      // Plan on scratch buffers of the alignment fftw_malloc gives; every object allocates its
      // buffers the same way, which is what new-array execution requires.
      double* real = fftw_alloc_real(static_cast<std::size_t>(size));
      fftw_complex* complex = fftw_alloc_complex(static_cast<std::size_t>(size / 2 + 1));
      it->second = forward ? fftw_plan_dft_r2c_1d(size, real, complex, FFTW_ESTIMATE)
                           : fftw_plan_dft_c2r_1d(size, complex, real, FFTW_ESTIMATE);
      fftw_free(real);
      fftw_free(complex);
      if (!it->second) fail(it, double_plans_, size);
    }
    return it->second;
  }

  fftwf_plan complex_float(int size) {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto [it, inserted] = float_plans_.try_emplace({size, Kind::ComplexFloatForward}, nullptr);
    if (inserted) {
      fftwf_complex* in = fftwf_alloc_complex(static_cast<std::size_t>(size));
      fftwf_complex* out = fftwf_alloc_complex(static_cast<std::size_t>(size));
      it->second = fftwf_plan_dft_1d(size, in, out, FFTW_FORWARD, FFTW_ESTIMATE);
      fftwf_free(in);
      fftwf_free(out);
      if (!it->second) fail(it, float_plans_, size);
    }
    return it->second;
  }

  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;

 private:
  using Key = std::pair<int, Kind>;

  PlanCache() = default;
  ~PlanCache() {
    for (auto& entry : double_plans_) fftw_destroy_plan(entry.second);
    for (auto& entry : float_plans_) fftwf_destroy_plan(entry.second);
  }

  template <class Map>
  [[noreturn]] static void fail(typename Map::iterator it, Map& plans, int size) {
    plans.erase(it);
    throw std::runtime_error("FFTW could not plan a transform of size " + std::to_string(size));
  }

  std::mutex mutex_;
  std::map<Key, fftw_plan> double_plans_;
  std::map<Key, fftwf_plan> float_plans_;
};

// Throws std::bad_alloc when FFTW has no memory left.
template <class T>
FftwBuffer<T> fftw_buffer(int count) {
  FftwBuffer<T> buffer(static_cast<T*>(fftw_malloc(sizeof(T) * static_cast<std::size_t>(count))));
  if (!buffer) throw std::bad_alloc();
  return buffer;
}

}  // namespace

void FftwFree::operator()(void* memory) const noexcept { fftw_free(memory); }

RealFft::RealFft(int size)
    : size_(size >= 1 ? size : throw std::invalid_argument("RealFft: size must be at least 1")),
      signal_(fftw_buffer<double>(size_)),
      spectrum_(fftw_buffer<std::complex<double>>(bins())),
      forward_plan_(PlanCache::instance().real(size_, true)),
      inverse_plan_(PlanCache::instance().real(size_, false)) {}

void RealFft::forward() {
  // std::complex<double> and fftw_complex (double[2]) have the same layout (FFTW manual §4.1.1).
  fftw_execute_dft_r2c(forward_plan_, signal_.get(), reinterpret_cast<fftw_complex*>(spectrum_.get()));
}

void RealFft::inverse() {
  fftw_execute_dft_c2r(inverse_plan_, reinterpret_cast<fftw_complex*>(spectrum_.get()), signal_.get());
}

RealFftPair::RealFftPair(int size)
    : size_(size >= 2 && size % 2 == 0
                ? size
                : throw std::invalid_argument("RealFftPair: size must be even and at least 2")),
      signals_(fftw_buffer<std::complex<float>>(size_)),
      spectrum_(fftw_buffer<std::complex<float>>(size_)),
      plan_(PlanCache::instance().complex_float(size_)) {}

void RealFftPair::power_spectra(float* power_a, float* power_b) {
  fftwf_execute_dft(plan_, reinterpret_cast<fftwf_complex*>(signals_.get()),
                    reinterpret_cast<fftwf_complex*>(spectrum_.get()));
  const std::complex<float>* z = spectrum_.get();
  const int half = size_ / 2;
  power_a[0] = z[0].real() * z[0].real();
  power_b[0] = z[0].imag() * z[0].imag();
  for (int k = 1; k <= half; ++k) {
    const std::complex<float> here = z[k];
    const std::complex<float> mirror = std::conj(z[size_ - k]);
    power_a[k] = 0.25f * std::norm(here + mirror);  // |2A[k]|² / 4
    power_b[k] = 0.25f * std::norm(here - mirror);  // |2i·B[k]|² / 4
  }
}

}  // namespace dancepro::audio
