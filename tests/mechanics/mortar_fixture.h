// The bonded mortar joint used by the mechanics tests and benchmarks (orders of magnitude of
// Lourenco 1996's brick-mortar interface; SI units, penalties per unit area), and the segment of
// one joint element between two hand-numbered edges.
#pragma once
#include "mesh/mesh.h"
#include "model/model.h"

namespace femdem::test {

inline InterfaceProperties mortar_properties() {
  InterfaceProperties p;
  p.pn = 1e11;
  p.pt = 4e10;
  p.mu = 0.75;
  p.bonded = true;
  p.c = 0.4e6;
  p.ft = 0.3e6;
  p.pf = 1e11;
  p.Gf = 20.0;
  p.Gf_II = 100.0;
  return p;
}

// The joint segment between edge a0 -> a1 and edge b0 -> b1 (node ids), facing each other:
// [0, sa1] of edge a matches the whole of edge b, sb from 1 to 0 (mesh.h); its length [m].
inline InterfaceSegment joint_segment(int a0, int a1, int b0, int b1, double sa1 = 1.0, double length = 1.0) {
  InterfaceSegment s;
  s.a0 = a0;
  s.a1 = a1;
  s.b0 = b0;
  s.b1 = b1;
  s.sa0 = 0.0;
  s.sa1 = sa1;
  s.sb0 = 1.0;
  s.sb1 = 0.0;
  s.length = length;
  return s;
}

}  // namespace femdem::test
