// Real-input discrete Fourier transforms of one size, through FFTW in double precision.
//
// Double precision because librosa transforms in float64 too (its frames are float32 samples
// times a float64 window, handed to numpy's FFT), and on these machines FFTW's double r2c costs
// the same as its float one.
//
// Plans are made once per size and direction for the whole process, with FFTW_ESTIMATE
// (deterministic: the same plan, hence the same bits, on every run; no measuring at start-up), and
// are shared by every RealFft of that size. Planning runs under a mutex because FFTW's planner is
// not thread-safe; executing is (new-array execute on the buffers each RealFft owns). So: one
// RealFft per thread, as many threads as you like.
#pragma once

#include <complex>
#include <span>

struct fftw_plan_s;

namespace dancepro::audio {

class RealFft {
 public:
  // `size` ≥ 1 points; sizes with small prime factors are fastest.
  explicit RealFft(int size);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int size() const { return size_; }
  int bins() const { return size_ / 2 + 1; }

  // The size() real samples that forward() transforms (and inverse() writes).
  std::span<double> signal() { return {signal_, static_cast<std::size_t>(size_)}; }
  // The bins() complex coefficients that forward() writes (and inverse() reads).
  std::span<std::complex<double>> spectrum() {
    return {spectrum_, static_cast<std::size_t>(bins())};
  }

  // spectrum()[k] = Σ_n signal()[n] · e^{−2πi·kn/size} (unnormalised). signal() is kept.
  void forward();
  // signal()[n] = Σ_k spectrum()[k] · e^{+2πi·kn/size} over all size() bins, the missing half
  // taken as the conjugate mirror (unnormalised: inverse(forward(x)) = size · x). Overwrites
  // spectrum().
  void inverse();

 private:
  int size_;
  double* signal_;
  std::complex<double>* spectrum_;
  fftw_plan_s* forward_plan_;
  fftw_plan_s* inverse_plan_;
};

}  // namespace dancepro::audio
