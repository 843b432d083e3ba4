#pragma once
#include <limits>
#include <span>
#include <vector>

namespace capek {

// Single-sided amplitude spectrum of a uniformly sampled real record, in the signal's own unit:
// a sine of amplitude A centred on a bin reads A there (the Hann window's coherent gain is divided
// out). Between bins the raw reading drops by up to 1.4 dB (Hann scalloping); the peak functions
// below interpolate that back.
struct Spectrum {
  std::vector<double> frequency_hz;  // bin k is at k·bin_width_hz, from 0 up to the Nyquist frequency
  std::vector<double> amplitude;     // same length as frequency_hz
  double sample_rate_hz = 0;
  double bin_width_hz = 0;  // sample_rate_hz / fft_size
  int samples = 0;          // length of the record the spectrum was computed from
  int fft_size = 0;         // after zero padding to a power of two

  bool empty() const { return amplitude.empty(); }
};

struct SpectralPeak {
  double frequency_hz = std::numeric_limits<double>::quiet_NaN();  // interpolated between bins
  double amplitude = std::numeric_limits<double>::quiet_NaN();     // interpolated: scalloping corrected
  int bin = -1;                                                    // the local-maximum bin it was refined from
  bool valid = false;
};

// Mean removed, Hann windowed, zero padded to the next power of two, radix-2 FFT. Returns an empty
// spectrum if the record has fewer than 4 samples, the sample rate is not positive and finite, or any
// sample is not finite (a gap cannot be dropped without breaking the uniform sampling).
Spectrum amplitude_spectrum(std::span<const double> x, double sample_rate_hz);

// The highest local maximum with f_min_hz ≤ f ≤ f_max_hz, refined between bins: from the ratio of
// the two highest bins through the Hann window's exact transform, which is exact for an isolated
// sine (noise and nearby components aside). A spectrum without samples/fft_size (not made by
// amplitude_spectrum) falls back to a parabola through the log amplitudes of the peak bin and its
// neighbours, which reads up to 3.8 % high half-way between bins. A range edge that is merely the
// top of a slope is not a peak: if the range holds no local maximum the result is invalid.
SpectralPeak dominant_peak(const Spectrum& spectrum, double f_min_hz, double f_max_hz);

// Up to max_peaks local maxima in [f_min_hz, f_max_hz], highest first, each at least
// min_separation_hz from every higher one already taken; refined as in dominant_peak. Window
// sidelobes (−31 dB for Hann) are local maxima too: callers that ask for more peaks than the signal
// has should threshold the amplitudes.
std::vector<SpectralPeak> peaks(const Spectrum& spectrum, int max_peaks, double f_min_hz, double f_max_hz,
                                double min_separation_hz);

// Plain statistics of a record. An empty record, or one with a NaN, gives NaN.
double mean(std::span<const double> x);
double rms(std::span<const double> x);     // √(mean of x²), the mean is not removed
double stddev(std::span<const double> x);  // population (÷N): equals rms(x − mean(x))
double peak_to_peak(std::span<const double> x);

}  // namespace capek
