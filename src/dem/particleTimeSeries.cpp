#include "dem/particleTimeSeries.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace fines::dem
{

const char* ParticleTimeSeriesWriter::header()
{
    return "time_s,id,fixed,radius_m,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,"
           "wx_rad_s,wy_rad_s,wz_rad_s,fhx_N,fhy_N,fhz_N,fdlvox_N,fdlvoy_N,fdlvoz_N,"
           "flubx_N,fluby_N,flubz_N,fcx_N,fcy_N,fcz_N,thx_N_m,thy_N_m,thz_N_m,ix,iy,iz";
}

ParticleTimeSeriesWriter::ParticleTimeSeriesWriter(const std::string& path)
    : path_(path), out_(path)
{
    if (!out_)
    {
        throw std::runtime_error("cannot write the particle time series '" + path + "'");
    }
    out_ << header() << '\n';
    out_.precision(12);
}

ParticleTimeSeriesWriter::ParticleTimeSeriesWriter(const std::string& path, double continueAfter)
    : path_(path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        *this = ParticleTimeSeriesWriter(path);
        return;
    }
    std::string line;
    const bool read = bool(std::getline(in, line));
    if (!read || (in.eof() && std::string(header()).rfind(line, 0) == 0))
    {
        // Empty, or the header alone, cut off or without its line end:
        // nothing to keep
        in.close();
        *this = ParticleTimeSeriesWriter(path);
        return;
    }
    if (line != header())
    {
        throw std::runtime_error("cannot continue the particle time series '" + path
                                 + "': its first line is not the header " + header());
    }
    // Rows are in time order: keep the bytes up to the first row after the
    // restart time (or the first line without its end, cut off by a stop)
    const double limit = continueAfter + 1e-9 * std::abs(continueAfter);
    std::streamoff keep = in.tellg();
    long lineNumber = 1;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (in.eof()) break; // no newline: a line cut off when the run stopped
        std::size_t used = 0;
        double t = 0.0;
        try
        {
            t = std::stod(line, &used);
        }
        catch (const std::exception&)
        {
            used = 0;
        }
        if (used == 0 || used >= line.size() || line[used] != ',')
        {
            throw std::runtime_error("cannot continue the particle time series '" + path
                                     + "': line " + std::to_string(lineNumber)
                                     + " does not start with a time: '" + line.substr(0, 60) + "'");
        }
        if (t > limit) break;
        keep = in.tellg();
    }
    in.close();
    std::error_code error;
    std::filesystem::resize_file(path, std::uintmax_t(keep), error);
    if (error)
    {
        throw std::runtime_error("cannot continue the particle time series '" + path
                                 + "': " + error.message());
    }
    out_.open(path, std::ios::app);
    if (!out_)
    {
        throw std::runtime_error("cannot write the particle time series '" + path + "'");
    }
    out_.precision(12);
}

void ParticleTimeSeriesWriter::write(const DemSystem& system)
{
    const Particles& P = system.particles();
    const Vector3 length = system.box().length();
    const auto put = [this](const Vector3& v) {
        out_ << ',' << v.x() << ',' << v.y() << ',' << v.z();
    };
    for (std::size_t p = 0; p < P.size(); ++p)
    {
        const Vector3 x = system.wrappedPosition(p);
        // images crossed up to now, including wraps since the last rebuild
        const Vector3 images = ((system.unwrappedPosition(p) - x).array() / length.array()).round();
        out_ << system.time() << ',' << P.id[p] << ',' << int(P.fixed[p]) << ',' << P.radius[p];
        put(x);
        put(P.velocity[p]);
        put(P.angularVelocity[p]);
        put(P.externalForce[p]);
        put(P.dlvoForce[p]);
        put(P.lubricationForce[p]);
        put(P.contactForce[p]);
        put(P.externalTorque[p]);
        out_ << ',' << long(images.x()) << ',' << long(images.y()) << ',' << long(images.z())
             << '\n';
    }
    out_.flush();
    if (!out_)
    {
        throw std::runtime_error("writing the particle time series '" + path_ + "' failed");
    }
}

void writeParticleState(const DemSystem& system, const std::string& path)
{
    ParticleTimeSeriesWriter(path).write(system);
}

} // namespace fines::dem
