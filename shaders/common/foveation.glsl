// Foveated tap counts (docs/foveation.md): a pass with a `foveation:` option runs fewer taps away
// from where the viewer looks. The host cuts the target into tiles and draws each with the share of
// the taps it keeps compiled in as FOVEATED_SHARE; a fragment runs ceil(share * full) of `full`
// taps (less 0.001, so float rounding never adds one), at least one. The count is a constant, so
// the technique's loop unrolls as an unfoveated one does.
// A technique opts in in its tap loop, `int samples = foveated_count(SAMPLES);`, and takes its
// pattern and normalisation over `samples`; any other program keeps the full count.
#ifdef FOVEATED_SHARE
#define foveated_count(full) max(1, int(ceil(float(full) * FOVEATED_SHARE - 1e-3)))
#else
#define foveated_count(full) (full)
#endif
