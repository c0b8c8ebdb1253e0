#pragma once
#include <string>
#include <vector>

#include "time_series.hpp"

namespace hf::analysis {

// Stacking (as seismologists de-noise waveforms): signals of one quantity (e.g. the 8 half-planes at
// one point) are cut into successive periods of length T from the first sample and averaged into
// one waveform W(phi), phi = j T / n_bins, j = 0..n_bins-1; samples are interpolated linearly in time.
struct StackSettings {
  double dt = 0;       // sampling interval (time units)
  double period = 0;   // T (time units)
  int periods = 10;    // periods to stack (fewer when the signal is shorter)
  int bins = 50;       // phase samples per period
};

int periods_available(std::size_t samples, double dt, double period, int wanted);
std::vector<double> stack(const std::vector<SignalView>& signals, const StackSettings& s);

// Phase (radians, in [0, 2 pi)) of the first harmonic: W ~ a0 + a1 cos(2 pi phi / T - theta).
double first_harmonic_phase(const std::vector<double>& waveform);
// Amplitude a1 of the first harmonic.
double first_harmonic_amplitude(const std::vector<double>& waveform);

// Time within the cycle (in [0, T)) of the waveform's maximum (or minimum), refined by a parabola
// through the neighbouring bins (the waveform is periodic).
double arrival_of_maximum(const std::vector<double>& waveform, double period);
double arrival_of_minimum(const std::vector<double>& waveform, double period);

// How much later b's first harmonic is than a's, as a fraction of the period, in (-1/2, 1/2]:
// positive when b lags a; anti-phase gives +1/2.
double phase_lag_fraction(const std::vector<double>& a, const std::vector<double>& b);

// Wraps a fraction of the period into (-1/2, 1/2]. Within 1e-9 of -1/2 it gives +1/2: an anti-phase
// pair's phase difference comes out of atan2 as 1/2 give or take round-off, and must not read
// "leads by 0.50 T" one time and "lags by 0.50 T" the next.
double wrap_lag_fraction(double x);

// "<later> lags <earlier> by 0.20 T" for a fraction >= 0, "<later> leads <earlier> by 0.20 T" for one
// < 0 (never a negative "lags by"); NaN: "no lag: no period to stack over".
std::string lag_text(double fraction, const std::string& later, const std::string& earlier);

}  // namespace hf::analysis
