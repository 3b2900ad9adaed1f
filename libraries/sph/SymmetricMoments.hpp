#pragma once
// Index maps for fully symmetric 3rd- and 4th-order tensors in 3-D, stored as their
// 10 and 15 independent entries (sorted index tuples in lexicographic order:
// 000 001 002 011 012 022 111 112 122 222, and 0000 0001 ... 2222).
// T, S and the first term of Chat (11) are sums over neighbours of products of e_ij only
// (grad W_ij = dW/dr e_ij), hence fully symmetric (NUMERICS.md, storage hint).
// All functions are meant to be called with compile-time indices (unrolled loops), where
// they fold to constants.
#include "parallel/Macros.hpp"

namespace gcsph::sph::moments {

GCSPH_HD constexpr void sort2(int& a, int& b)
{
  if (a > b) {
    const int t = a;
    a = b;
    b = t;
  }
}

// Position of (a, b, c) among the 10 entries.
GCSPH_HD constexpr int index3(int a, int b, int c)
{
  sort2(a, b);
  sort2(b, c);
  sort2(a, b);
  // Tuples with first index a start at 0, 6, 9; within, (b, c) with a <= b <= c.
  if (a == 0) return b == 0 ? c : (b == 1 ? 2 + c : 5);
  if (a == 1) return b == 1 ? 5 + c : 8;
  return 9;
}

// Position of (a, b, c, d) among the 15 entries.
GCSPH_HD constexpr int index4(int a, int b, int c, int d)
{
  sort2(a, b);
  sort2(c, d);
  sort2(a, c);
  sort2(b, d);
  sort2(b, c);
  // first index 0: the 10 sorted triples of (b, c, d) follow at 0..9; first index 1: 10..13; 2: 14.
  if (a == 0) return index3(b, c, d);
  if (a == 1) return b == 1 ? (c == 1 ? 9 + d : 12) : 13;
  return 14;
}

// The sorted tuple at position k (inverse of index3 / index4), k a compile-time constant.
GCSPH_HD constexpr int tuple3(int k, int slot)
{
  constexpr int t[10][3] = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 1, 1}, {0, 1, 2},
                            {0, 2, 2}, {1, 1, 1}, {1, 1, 2}, {1, 2, 2}, {2, 2, 2}};
  return t[k][slot];
}
GCSPH_HD constexpr int tuple4(int k, int slot)
{
  constexpr int t[15][4] = {{0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 2}, {0, 0, 1, 1}, {0, 0, 1, 2},
                            {0, 0, 2, 2}, {0, 1, 1, 1}, {0, 1, 1, 2}, {0, 1, 2, 2}, {0, 2, 2, 2},
                            {1, 1, 1, 1}, {1, 1, 1, 2}, {1, 1, 2, 2}, {1, 2, 2, 2}, {2, 2, 2, 2}};
  return t[k][slot];
}

// Voigt order of the 6 index pairs (c <= d) used for the unknowns and equations of (11):
// xx yy zz xy xz yz.
GCSPH_HD constexpr int voigtFirst(int p) { return p < 3 ? p : (p == 5 ? 1 : 0); }
GCSPH_HD constexpr int voigtSecond(int p) { return p < 3 ? p : (p == 3 ? 1 : 2); }

}  // namespace gcsph::sph::moments
