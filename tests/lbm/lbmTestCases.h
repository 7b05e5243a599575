// Shared set-ups of the lattice Boltzmann tests
#pragma once

#include "lbm/fluidLattice.h"

#include <cmath>
#include <cstring>

namespace fines::lbm::test
{

//- A periodic box of nx x ny x nz cells
inline Domain periodicBox(int nx, int ny, int nz)
{
    Domain d;
    d.nx = nx;
    d.ny = ny;
    d.nz = nz;
    return d;
}

//- A non-uniform state: a shear wave and a density wave, different along each
//  axis, small enough for the weakly compressible scheme
inline CellState wavyState(const Domain& d, int ix, int iy, int iz)
{
    const double pi = 3.14159265358979323846;
    const double x = 2.0*pi*(ix + 0.5)/d.nx, y = 2.0*pi*(iy + 0.5)/d.ny,
                 z = 2.0*pi*(iz + 0.5)/d.nz;
    CellState s;
    s.rho = 1.0 + 0.01*std::sin(x + 2.0*y)*std::cos(z);
    s.u = {0.02*std::sin(y)*std::cos(z), 0.015*std::cos(x + z), -0.01*std::sin(x)*std::sin(y)};
    return s;
}

inline void initialiseWavy(FluidLattice& fluid)
{
    const Domain d = fluid.domain();
    fluid.initialise([d](int ix, int iy, int iz) { return wavyState(d, ix, iy, iz); });
}

//- Whether two lattices hold the same populations, bit for bit
inline bool samePopulations(const FluidLattice& a, const FluidLattice& b)
{
    const Domain& d = a.domain();
    for (int iz = 0; iz < d.nz; ++iz)
        for (int iy = 0; iy < d.ny; ++iy)
            for (int ix = 0; ix < d.nx; ++ix)
            {
                const auto fa = a.populations(ix, iy, iz), fb = b.populations(ix, iy, iz);
                if (std::memcmp(fa.data(), fb.data(), sizeof(fa)) != 0) return false;
            }
    return true;
}

} // namespace fines::lbm::test
