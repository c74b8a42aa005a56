// DCT-II lines by Makhoul's algorithm (J. Makhoul, "A fast cosine transform in one and two dimensions",
// IEEE Trans. ASSP 28(1), 27-34, 1980): the line x reordered as v = (x0, x2, x4, ..., x5, x3, x1) has the DFT V,
// and REDFT10(x)_k = 2 Re(exp(-i pi k / 2n) V_k). The inverse runs the same steps backwards:
// V_k = exp(i pi k / 2n) (Y_k - i Y_{n-k}) (Y_n = 0) is twice the DFT of v, so the complex-to-real
// DFT returns 2n v, the scale of FFTW's REDFT01 (the solver's norm stays 2n). FFTW's real-to-complex
// DFT has SIMD codelets, its REDFT10 none: at n = 400 the two differ 3.6x on the development machine.
#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <stdexcept>

#include "ibmfem/core/fluid/fftw_wisdom.h"
#include "poisson_fft_impl.h"

namespace ibmfem {

void FftPoissonSolver::Impl::makeDctPlans() {
  makhoul = true;
  ldm = 2 * (n_t / 2 + 1);
  tw_cos.resize(n_t / 2 + 1);
  tw_sin.resize(n_t / 2 + 1);
  for (int k = 0; k <= n_t / 2; ++k) {
    tw_cos[k] = std::cos(M_PI * k / (2.0 * n_t));
    tw_sin[k] = std::sin(M_PI * k / (2.0 * n_t));
  }
  scratch.assign(1, std::vector<double>(static_cast<std::size_t>(kBlock) * ldm, 0.0));
}

std::array<fftw_plan, 2> FftPoissonSolver::Impl::planDct(int count, unsigned flags) {
  double* v = scratch[0].data();  // the caller holds the planner lock, with 1 thread per plan
  auto* z = reinterpret_cast<fftw_complex*>(v);
  int n[1] = {n_t};
  const fftw_plan fwd = fftw_wisdom::plan([&](unsigned f) {
    return fftw_plan_many_dft_r2c(1, n, count, v, nullptr, 1, ldm, z, nullptr, 1, ldm / 2, f);
  }, flags);
  const fftw_plan bwd = fftw_wisdom::plan([&](unsigned f) {
    return fftw_plan_many_dft_c2r(1, n, count, z, nullptr, 1, ldm / 2, v, nullptr, 1, ldm, f);
  }, flags);
  if (!fwd || !bwd) throw std::runtime_error("poisson: FFTW could not create a plan");
  return {fwd, bwd};
}

void FftPoissonSolver::Impl::dctBlock(double* lines, int count, bool forward, double* scr) const {
  const int n = n_t, half = n / 2;
  auto* z = reinterpret_cast<fftw_complex*>(scr);
  if (forward) {
    for (int l = 0; l < count; ++l) {
      const double* x = lines + lineOffset(l);
      double* v = scr + static_cast<std::size_t>(l) * ldm;
      for (int j = 0; 2 * j < n; ++j) v[j] = x[2 * j];
      for (int j = 0; 2 * j + 1 < n; ++j) v[n - 1 - j] = x[2 * j + 1];
    }
    fftw_execute_dft_r2c(blockPlan(count, true), scr, z);
    for (int l = 0; l < count; ++l) {
      const double* V = scr + static_cast<std::size_t>(l) * ldm;  // (re, im) of k = 0 .. n/2
      double* y = lines + lineOffset(l);
      y[0] = 2.0 * V[0];
      for (int k = 1; k <= half; ++k) {
        const double re = V[2 * k], im = V[2 * k + 1], c = tw_cos[k], s = tw_sin[k];
        y[k] = 2.0 * (c * re + s * im);               // 2 Re(exp(-i pi k / 2n) V_k)
        if (n - k != k) y[n - k] = -2.0 * (c * im - s * re);  // -2 Im(...): V_{n-k} = conj(V_k)
      }
    }
    return;
  }
  for (int l = 0; l < count; ++l) {
    const double* y = lines + lineOffset(l);
    double* V = scr + static_cast<std::size_t>(l) * ldm;
    V[0] = y[0];
    V[1] = 0.0;
    for (int k = 1; k <= half; ++k) {
      const double a = y[k], b = y[n - k], c = tw_cos[k], s = tw_sin[k];
      V[2 * k] = a * c + b * s;  // (Y_k - i Y_{n-k}) exp(i pi k / 2n)
      V[2 * k + 1] = a * s - b * c;
    }
    if (n % 2 == 0) V[2 * half + 1] = 0.0;  // the Nyquist coefficient of real data is real
  }
  fftw_execute_dft_c2r(blockPlan(count, false), z, scr);
  for (int l = 0; l < count; ++l) {
    const double* v = scr + static_cast<std::size_t>(l) * ldm;
    double* x = lines + lineOffset(l);
    for (int j = 0; 2 * j < n; ++j) x[2 * j] = v[j];
    for (int j = 0; 2 * j + 1 < n; ++j) x[2 * j + 1] = v[n - 1 - j];
  }
}

}  // namespace ibmfem
