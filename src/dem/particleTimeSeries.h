// The particle time series: the one CSV format in which every tool of the
// project (DEM driver, lattice Boltzmann reference, OpenFOAM solver) writes its
// particles, one row per particle and output time.
//
// Columns: time_s,id,fixed,radius_m,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,
// wx_rad_s,wy_rad_s,wz_rad_s,fhx_N,fhy_N,fhz_N,fdlvox_N,fdlvoy_N,fdlvoz_N,
// flubx_N,fluby_N,flubz_N,fcx_N,fcy_N,fcz_N,thx_N_m,thy_N_m,thz_N_m,ix,iy,iz
// (h = hydrodynamic, c = contact; forces and the hydrodynamic torque th are
// totals on the particle, the torque about its centre; x is the
// position inside the box and i the periodic images crossed, so that the
// unwrapped position is x + i * box length).
#pragma once

#include "dem/demSystem.h"

#include <fstream>
#include <string>

namespace fines::dem
{

class ParticleTimeSeriesWriter
{
  public:
    //- Opens (truncates) the file and writes the header; throws
    //  std::runtime_error naming the file when it cannot be written
    explicit ParticleTimeSeriesWriter(const std::string& path);

    //- Continue an existing series after a restart: keep the header and the
    //  rows of time_s <= continueAfter [s] (relative tolerance 1e-9, so that
    //  the restart time's own rows stay, once), drop the later ones and any
    //  cut-off last line, then append. A missing file is started fresh.
    //  Throws std::runtime_error naming the file when its header is not this
    //  format's or a row's time cannot be read.
    ParticleTimeSeriesWriter(const std::string& path, double continueAfter);

    //- One row per particle at the system's current time; flushed, so that
    //  the file holds every written state if the run stops later
    void write(const DemSystem& system);

    const std::string& path() const { return path_; }

    static const char* header();

  private:
    std::string path_;
    std::ofstream out_;
};

//- Write the current state alone to a file of the same format
void writeParticleState(const DemSystem& system, const std::string& path);

} // namespace fines::dem
