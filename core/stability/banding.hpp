// Banding: stripes along screen rows, as depth-precision and sample-pattern artefacts draw them
// across an open floor. The measure is the peak of the amplitude spectrum of the image's row means.
#pragma once

#include "image/image.hpp"

namespace aolab {

struct Banding {
  double peak_amplitude = 0;  // of a sinusoid across rows: a * sin(2 pi row / period) gives a
  double peak_period_rows = 0;
  int rows = 0;  // rows the spectrum covers
};

// Over the longest run of consecutive rows with at least a quarter of their pixels in `mask`:
// each row's mean of `values` over the mask, a least-squares line through the means removed (a
// smooth gradient is no stripe), and the amplitude spectrum, (2 / n) |DFT|, searched for its peak
// at periods from just over 2 rows to a quarter of the run (slower change is shading, not banding). A run
// shorter than 8 rows gives no spectrum: zeros.
Banding row_banding(const Image& values, const Image& mask);

}  // namespace aolab
