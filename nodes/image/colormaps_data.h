#pragma once
#include "texgraph/export.h"
// Published polynomial fits of perceptual colour maps, typed in from their sources. Each gives the
// display-referred (sRGB-encoded) colour for t in [0, 1].
//
// viridis, inferno, magma: Matt Zucker ("mattz"), "fitting polynomials to matplotlib colormaps",
//   https://www.shadertoy.com/view/WlfXRN (CC0): degree-6 minimax fits of the BIDS/matplotlib tables
//   (https://github.com/BIDS/colormap/blob/master/colormaps.py, CC0); off by up to ~5/255 at the ends.
// turbo: Anton Mikhailov (colour map design) and Ruofei Du (polynomial), Google, 2019, Apache-2.0:
//   https://gist.github.com/mikhailov-work/0d177465a8151eb6ede1768d51d476c7,
//   https://ai.googleblog.com/2019/08/turbo-improved-rainbow-colormap-for.html.
TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::colormaps {

// c[k][channel]: colour = c0 + t (c1 + t (c2 + ... + t c6)).
struct Poly6 {
  double c[7][3];
};

extern const Poly6 kViridis;
extern const Poly6 kInferno;
extern const Poly6 kMagma;
extern const Poly6 kTurbo;  // degree 5; c[6] is zero

}  // namespace imaging::colormaps
TEXGRAPH_END_NAMESPACE  // namespace texgraph
