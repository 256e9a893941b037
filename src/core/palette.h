#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace tandem {

struct Rgb {
  std::uint8_t r{}, g{}, b{};
};

// The one palette of Tandem: methods in the plots, platoons in SUMO and its
// GUI. Okabe-Ito (blue, vermillion, bluish green, orange, reddish purple,
// sky blue, yellow, black), then grey, wine, olive and indigo from Tol's
// muted scheme, so that a compare's nine methods get nine colours.
inline Rgb PaletteRgb(std::size_t index) {
  static constexpr std::array<Rgb, 12> kColours = {{{0, 114, 178},
                                                    {213, 94, 0},
                                                    {0, 158, 115},
                                                    {230, 159, 0},
                                                    {204, 121, 167},
                                                    {86, 180, 233},
                                                    {240, 228, 66},
                                                    {40, 40, 40},
                                                    {136, 136, 136},
                                                    {136, 34, 85},
                                                    {153, 153, 51},
                                                    {51, 34, 136}}};
  return kColours[index % kColours.size()];
}

}  // namespace tandem
