// OCCT's own evaluation speed, in C++ with no Python: the peer row "OCCT in C++" of bench/evaluate.py.
//
// Built and run by bench/evaluate.py when g++ and OCCT's headers are present (Debian:
// libocct-foundation-dev, libocct-modeling-data-dev):
//   g++ -O2 -std=c++17 -I/usr/include/opencascade surface_eval.cpp -lTKG3d -lTKMath -lTKernel
//   ./a.out in.bin out.bin repeat
// in.bin (float64, little-endian): p q nu nv nku nkv; u knots, u mults, v knots, v mults; poles
// (nu x nv x 3, row-major), weights (nu x nv); n_grid; the grid's parameters (n_grid); n_sc;
// scattered u (n_sc), scattered v (n_sc).
// It times, through GeomAdaptor_Surface (OCCT's evaluator with its span cache, the path OCCT's own
// algorithms take): D0 on the n_grid x n_grid grid, D0 at the scattered parameters, and D1 + the
// unit normal on the grid. stdout: one line per workload "name median_s min_s max_s". out.bin: the
// grid points, the scattered points and the grid normals (float64) for the caller's check.
#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

static std::vector<double> in;
static size_t at = 0;
static double next() { return in.at(at++); }

template <class F>
static void timed(const char* name, int repeat, F f) {
  std::vector<double> t;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::vector<double> s = t;
  std::sort(s.begin(), s.end());
  std::printf("%s %.9g %.9g %.9g\n", name, s[s.size() / 2], s.front(), s.back());
}

int main(int argc, char** argv) {
  if (argc < 4) return 2;
  std::ifstream f(argv[1], std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  in.resize(bytes.size() / sizeof(double));
  std::copy(bytes.data(), bytes.data() + in.size() * sizeof(double), reinterpret_cast<char*>(in.data()));
  const int repeat = std::stoi(argv[3]);
  const int p = int(next()), q = int(next()), nu = int(next()), nv = int(next());
  const int nku = int(next()), nkv = int(next());
  TColStd_Array1OfReal uk(1, nku), vk(1, nkv);
  TColStd_Array1OfInteger um(1, nku), vm(1, nkv);
  for (int i = 1; i <= nku; ++i) uk(i) = next();
  for (int i = 1; i <= nku; ++i) um(i) = int(next());
  for (int i = 1; i <= nkv; ++i) vk(i) = next();
  for (int i = 1; i <= nkv; ++i) vm(i) = int(next());
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  TColStd_Array2OfReal w(1, nu, 1, nv);
  for (int i = 1; i <= nu; ++i)
    for (int j = 1; j <= nv; ++j) {
      const double x = next(), y = next(), z = next();
      poles(i, j) = gp_Pnt(x, y, z);
    }
  for (int i = 1; i <= nu; ++i)
    for (int j = 1; j <= nv; ++j) w(i, j) = next();
  const int ng = int(next());
  std::vector<double> g(ng);
  for (auto& x : g) x = next();
  const int ns = int(next());
  std::vector<double> su(ns), sv(ns);
  for (auto& x : su) x = next();
  for (auto& x : sv) x = next();

  Handle(Geom_BSplineSurface) s = new Geom_BSplineSurface(poles, w, uk, vk, um, vm, p, q);
  GeomAdaptor_Surface a(s);
  std::vector<double> grid(size_t(ng) * ng * 3), sc(size_t(ns) * 3), nrm(size_t(ng) * ng * 3);
  timed("grid", repeat, [&] {
    gp_Pnt pt;
    size_t k = 0;
    for (int i = 0; i < ng; ++i)
      for (int j = 0; j < ng; ++j) {
        a.D0(g[i], g[j], pt);
        grid[k++] = pt.X();
        grid[k++] = pt.Y();
        grid[k++] = pt.Z();
      }
  });
  timed("scattered", repeat, [&] {
    gp_Pnt pt;
    size_t k = 0;
    for (int m = 0; m < ns; ++m) {
      a.D0(su[m], sv[m], pt);
      sc[k++] = pt.X();
      sc[k++] = pt.Y();
      sc[k++] = pt.Z();
    }
  });
  // points, du and dv are stored as surfbridge stores them (the same memory traffic); normals go to out.bin
  std::vector<double> d1(size_t(ng) * ng * 9);
  timed("normals", repeat, [&] {
    gp_Pnt pt;
    gp_Vec du, dv;
    size_t k = 0;
    for (int i = 0; i < ng; ++i)
      for (int j = 0; j < ng; ++j, ++k) {
        a.D1(g[i], g[j], pt, du, dv);
        gp_Vec n = du.Crossed(dv);
        const double len = n.Magnitude();
        if (len > 0) n /= len;
        double* o = &d1[9 * k];
        o[0] = pt.X(), o[1] = pt.Y(), o[2] = pt.Z();
        o[3] = du.X(), o[4] = du.Y(), o[5] = du.Z();
        nrm[3 * k] = n.X(), nrm[3 * k + 1] = n.Y(), nrm[3 * k + 2] = n.Z();
        o[6] = dv.X(), o[7] = dv.Y(), o[8] = dv.Z();
      }
  });
  std::ofstream o(argv[2], std::ios::binary);
  o.write(reinterpret_cast<const char*>(grid.data()), grid.size() * sizeof(double));
  o.write(reinterpret_cast<const char*>(sc.data()), sc.size() * sizeof(double));
  o.write(reinterpret_cast<const char*>(nrm.data()), nrm.size() * sizeof(double));
  return 0;
}
