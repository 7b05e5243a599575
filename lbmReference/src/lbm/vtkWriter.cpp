#include "lbm/vtkWriter.h"

#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fines::lbm
{

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "writeVti writes LittleEndian raw data");

void writeVti(const std::string& path, const FluidLattice& fluid, const LatticeUnits& units,
              const std::array<double, 3>& origin)
{
    const Domain& d = fluid.domain();
    const MacroscopicFields f = fluid.fields();
    const std::size_t cells = f.rho.size();

    std::vector<double> density(cells), velocity(3 * cells), pressure(cells);
    const double p0 = units.pressureToSI(1.0);
    for (std::size_t n = 0; n < cells; ++n)
    {
        density[n] = units.densityToSI(f.rho[n]);
        for (int a = 0; a < 3; ++a) velocity[3 * n + a] = units.velocityToSI(f.u[n][a]);
        pressure[n] = units.pressureToSI(f.rho[n]) - p0;
    }

    struct Array
    {
        const char* name;
        int components;
        const std::vector<double>* data;
    };
    const Array arrays[] = {
        {"density", 1, &density}, {"velocity", 3, &velocity}, {"pressure", 1, &pressure}};

    std::ostringstream head;
    head << std::setprecision(17);
    head << "<?xml version=\"1.0\"?>\n"
         << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
            "header_type=\"UInt64\">\n";
    const std::string extent = "0 " + std::to_string(d.nx - 1) + " 0 " + std::to_string(d.ny - 1)
                               + " 0 " + std::to_string(d.nz - 1);
    head << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << origin[0] + 0.5 * units.dx
         << " " << origin[1] + 0.5 * units.dx << " " << origin[2] + 0.5 * units.dx
         << "\" Spacing=\"" << units.dx << " " << units.dx << " " << units.dx << "\">\n"
         << "    <Piece Extent=\"" << extent << "\">\n"
         << "      <PointData Scalars=\"density\" Vectors=\"velocity\">\n";
    std::uint64_t offset = 0;
    for (const Array& a : arrays)
    {
        head << "        <DataArray type=\"Float64\" Name=\"" << a.name
             << "\" NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\""
             << offset << "\"/>\n";
        offset += sizeof(std::uint64_t) + a.data->size() * sizeof(double);
    }
    head << "      </PointData>\n"
         << "    </Piece>\n"
         << "  </ImageData>\n"
         << "  <AppendedData encoding=\"raw\">\n   _";

    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error("lbm::writeVti: cannot open " + path);
    const std::string h = head.str();
    out.write(h.data(), std::streamsize(h.size()));
    for (const Array& a : arrays)
    {
        const std::uint64_t bytes = a.data->size() * sizeof(double);
        out.write(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
        out.write(reinterpret_cast<const char*>(a.data->data()), std::streamsize(bytes));
    }
    out << "\n  </AppendedData>\n</VTKFile>\n";
    if (!out) throw std::runtime_error("lbm::writeVti: writing " + path + " failed");
}

} // namespace fines::lbm
