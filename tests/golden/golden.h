// Golden references: per-particle quantities (force, torque, position,
// velocity, ...) of a fixed scene, kept as JSON under tests/reference/ and
// compared by the tests within a stated tolerance, so that a change which
// moves a result fails a test until its reference is deliberately rewritten.
// The format is described in tests/reference/README.md; tests/golden/
// compareGolden.py reads and writes the same files for the outputs of the
// executables.
//
// A test builds a Reference (what it is, the scene and coefficients it came
// from, the quantities with their tolerances) and calls compareOrWrite(): with
// FINES_REGENERATE_GOLDEN=1 in the environment the file is (re)written and no
// comparison is made; otherwise every value is checked against the file, and
// each mismatch is one message naming the file, the quantity, the particle
// and component, the value, the reference and the tolerance.
//
// After the tests of LAMMPS (unittest/force-styles/tests/*.yaml: coefficients,
// per-atom forces, a tolerance, and a writer that regenerates on request).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fines::golden
{

//- A value v passes against the reference r when
//  |v - r| <= relative |r| + absolute (absolute: the floor for values near zero,
//  in the quantity's unit)
struct Tolerance
{
    double relative = 0.0;
    double absolute = 0.0;
};

//- One per-particle quantity at one moment of the run: values[p] holds the
//  components of particle p (three for a vector, one for a scalar)
struct Quantity
{
    //- "force", "torque", "position", ...
    std::string name;
    //- When it was taken: "step 0", "t = 1e-05 s", ...
    std::string at;
    //- SI unit, for the reader
    std::string unit;
    Tolerance tolerance;
    std::vector<std::vector<double>> values;
};

//- The largest magnitude of any component of values (the scale a floor of an
//  absolute tolerance is set from)
double largestMagnitude(const std::vector<std::vector<double>>& values);

//- Per-particle rows of an array of vectors
std::vector<std::vector<double>> rows(const std::vector<Eigen::Vector3d>& vectors);

//- Whether the environment asks for the references to be rewritten
//  (FINES_REGENERATE_GOLDEN=1)
bool regenerating();

class Reference
{
public:
    //- path: the reference file; what: a sentence saying what it holds;
    //  generator: the test that writes it (for the reader of the file)
    Reference(std::string path, std::string what, std::string generator);

    //- The scene and coefficients the quantities come from; compared with
    //  the file's too (a reference of another scene is no reference)
    nlohmann::json& scene() { return scene_; }

    //- Add a quantity; its tolerance is the one the file will hold
    void add(Quantity quantity);
    //- A quantity from per-particle vectors, with the absolute floor
    //  floorFactor times its largest component magnitude (at least
    //  minimumFloor)
    void addVectors(const std::string& name, const std::string& at, const std::string& unit,
                    const std::vector<Eigen::Vector3d>& vectors, double relative,
                    double floorFactor, double minimumFloor = 0.0);

    //- With regenerating(): write the file, return nothing. Otherwise
    //  compare with the file: one message per mismatch (at most
    //  maxMessagesPerQuantity per quantity, then a count), empty when all
    //  values pass. The tolerance used is the file's.
    std::vector<std::string> compareOrWrite(std::size_t maxMessagesPerQuantity = 10) const;

    //- The reference as JSON, in the file's layout
    nlohmann::ordered_json toJson() const;

    const std::string& path() const { return path_; }

private:
    std::vector<std::string> compare(const nlohmann::json& reference,
                                     std::size_t maxMessagesPerQuantity) const;

    std::string path_;
    std::string what_;
    std::string generator_;
    nlohmann::json scene_ = nlohmann::json::object();
    std::vector<Quantity> quantities_;
};

//- JSON text with arrays of numbers on one line (one particle a line) and
//  every double written to round-trip exactly
std::string formatJson(const nlohmann::ordered_json& value);

} // namespace fines::golden
