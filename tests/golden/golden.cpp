#include "golden.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fines::golden
{

namespace
{

using nlohmann::json;

std::string number(double x)
{
    std::ostringstream s;
    s.precision(13);
    s << x;
    return s.str();
}

bool allNumbers(const nlohmann::ordered_json& array)
{
    return std::all_of(array.begin(), array.end(),
                       [](const nlohmann::ordered_json& v) { return v.is_number(); });
}

void formatInto(const nlohmann::ordered_json& value, int indent, std::string& out)
{
    const std::string pad(2*(indent + 1), ' ');
    const std::string close(2*indent, ' ');
    if (value.is_object() && !value.empty())
    {
        out += "{\n";
        std::size_t i = 0;
        for (auto it = value.begin(); it != value.end(); ++it, ++i)
        {
            out += pad + nlohmann::ordered_json(it.key()).dump() + ": ";
            formatInto(it.value(), indent + 1, out);
            out += i + 1 < value.size() ? ",\n" : "\n";
        }
        out += close + "}";
    }
    else if (value.is_array() && !value.empty() && !allNumbers(value))
    {
        out += "[\n";
        for (std::size_t i = 0; i < value.size(); ++i)
        {
            out += pad;
            formatInto(value[i], indent + 1, out);
            out += i + 1 < value.size() ? ",\n" : "\n";
        }
        out += close + "]";
    }
    else if (value.is_array())
    {
        out += "[";
        for (std::size_t i = 0; i < value.size(); ++i)
        {
            out += (i ? ", " : "") + value[i].dump();
        }
        out += "]";
    }
    else
    {
        out += value.dump();
    }
}

const char* componentName(std::size_t c, std::size_t components)
{
    static const char* xyz[] = {"x", "y", "z"};
    return components == 3 && c < 3 ? xyz[c] : nullptr;
}

//- "quantity force at step 0"
std::string label(const std::string& name, const std::string& at)
{
    return "quantity " + name + " at " + at;
}

std::string mismatch(const std::string& path, const Quantity& q, std::size_t p, std::size_t c,
                     std::size_t components, double value, double reference, double allowed)
{
    const char* axis = componentName(c, components);
    std::ostringstream s;
    s << path << ": " << label(q.name, q.at) << ", particle " << p << ", component "
      << (axis ? axis : std::to_string(c).c_str()) << ": " << number(value) << " " << q.unit
      << " against the reference " << number(reference) << ", |difference| "
      << number(std::abs(value - reference)) << " above the tolerance " << number(allowed)
      << " (relative " << number(q.tolerance.relative) << ", absolute "
      << number(q.tolerance.absolute) << ")";
    return s.str();
}

//- The reference's quantity name at at, or nullptr
const json* findQuantity(const json& reference, const std::string& name, const std::string& at)
{
    for (const json& q : reference.at("quantities"))
    {
        if (q.at("name") == name && q.at("at") == at) return &q;
    }
    return nullptr;
}

//- Messages for the values of ours against the reference entry ref, with the
//  reference's tolerance
void compareValues(const std::string& path, const Quantity& ours, const json& ref,
                   std::size_t maxMessages, std::vector<std::string>& messages)
{
    Quantity q = ours;
    q.tolerance = {ref.at("tolerance").at("relative").get<double>(),
                   ref.at("tolerance").at("absolute").get<double>()};
    const json& values = ref.at("values");
    if (values.size() != q.values.size())
    {
        messages.push_back(path + ": " + label(q.name, q.at) + ": "
                           + std::to_string(q.values.size()) + " particles against the reference's "
                           + std::to_string(values.size()));
        return;
    }
    std::size_t found = 0;
    for (std::size_t p = 0; p < values.size(); ++p)
    {
        if (values[p].size() != q.values[p].size())
        {
            messages.push_back(path + ": " + label(q.name, q.at) + ", particle "
                               + std::to_string(p) + ": "
                               + std::to_string(q.values[p].size())
                               + " components against the reference's "
                               + std::to_string(values[p].size()));
            return;
        }
        for (std::size_t c = 0; c < values[p].size(); ++c)
        {
            const double r = values[p][c].get<double>();
            const double v = q.values[p][c];
            const double allowed = q.tolerance.relative*std::abs(r) + q.tolerance.absolute;
            // Written so that a NaN value fails
            if (std::abs(v - r) <= allowed) continue;
            if (++found <= maxMessages)
            {
                messages.push_back(mismatch(path, q, p, c, values[p].size(), v, r, allowed));
            }
        }
    }
    if (found > maxMessages)
    {
        messages.push_back(path + ": " + label(q.name, q.at) + ": "
                           + std::to_string(found - maxMessages) + " more mismatches");
    }
}

} // namespace

double largestMagnitude(const std::vector<std::vector<double>>& values)
{
    double largest = 0.0;
    for (const auto& row : values)
    {
        for (double v : row) largest = std::max(largest, std::abs(v));
    }
    return largest;
}

std::vector<std::vector<double>> rows(const std::vector<Eigen::Vector3d>& vectors)
{
    std::vector<std::vector<double>> out;
    out.reserve(vectors.size());
    for (const Eigen::Vector3d& v : vectors) out.push_back({v[0], v[1], v[2]});
    return out;
}

bool regenerating()
{
    const char* flag = std::getenv("FINES_REGENERATE_GOLDEN");
    return flag && std::string(flag) == "1";
}

std::string formatJson(const nlohmann::ordered_json& value)
{
    std::string out;
    formatInto(value, 0, out);
    return out + "\n";
}

Reference::Reference(std::string path, std::string what, std::string generator)
    : path_(std::move(path)), what_(std::move(what)), generator_(std::move(generator))
{}

void Reference::add(Quantity quantity)
{
    quantities_.push_back(std::move(quantity));
}

void Reference::addVectors(const std::string& name, const std::string& at,
                           const std::string& unit, const std::vector<Eigen::Vector3d>& vectors,
                           double relative, double floorFactor, double minimumFloor)
{
    Quantity q{name, at, unit, {}, rows(vectors)};
    q.tolerance = {relative, std::max(minimumFloor, floorFactor*largestMagnitude(q.values))};
    add(std::move(q));
}

nlohmann::ordered_json Reference::toJson() const
{
    using ordered = nlohmann::ordered_json;
    ordered quantities = ordered::array();
    for (const Quantity& q : quantities_)
    {
        quantities.push_back({{"name", q.name},
                              {"at", q.at},
                              {"unit", q.unit},
                              {"tolerance",
                               {{"relative", q.tolerance.relative},
                                {"absolute", q.tolerance.absolute}}},
                              {"values", q.values}});
    }
    ordered out = ordered::object();
    out["what"] = what_;
    out["generator"] = generator_;
    out["regenerate"] = "FINES_REGENERATE_GOLDEN=1 ctest --test-dir build -R golden";
    // The scene's doubles round-trip exactly through their text
    out["scene"] = ordered::parse(scene_.dump());
    out["quantities"] = quantities;
    return out;
}

std::vector<std::string> Reference::compareOrWrite(std::size_t maxMessagesPerQuantity) const
{
    if (regenerating())
    {
        std::ofstream out(path_);
        out << formatJson(toJson());
        if (!out) throw std::runtime_error(path_ + ": cannot be written");
        return {};
    }
    std::ifstream in(path_);
    if (!in)
    {
        return {path_ + ": cannot be read; write it with FINES_REGENERATE_GOLDEN=1"};
    }
    json reference;
    try
    {
        reference = json::parse(in);
    }
    catch (const json::exception& e)
    {
        return {path_ + ": not a reference file: " + e.what()};
    }
    try
    {
        return compare(reference, maxMessagesPerQuantity);
    }
    catch (const json::exception& e)
    {
        return {path_ + ": not a reference file: " + e.what()};
    }
}

std::vector<std::string> Reference::compare(const json& reference,
                                            std::size_t maxMessagesPerQuantity) const
{
    std::vector<std::string> messages;
    // The scene: every input the reference was made from, exactly
    for (const json& change : json::diff(reference.at("scene"), scene_))
    {
        const std::string where = change.at("path").get<std::string>();
        const json ours = change.contains("value") ? change.at("value") : json("(absent)");
        const json::json_pointer pointer(where);
        const json theirs =
            reference.at("scene").contains(pointer) ? reference.at("scene").at(pointer) : json("(absent)");
        messages.push_back(path_ + ": scene" + where + ": " + ours.dump() + " against the reference "
                           + theirs.dump() + " (the test's scene is not the reference's)");
    }
    for (const Quantity& q : quantities_)
    {
        const json* ref = findQuantity(reference, q.name, q.at);
        if (!ref)
        {
            messages.push_back(path_ + ": " + label(q.name, q.at) + ": not in the reference");
            continue;
        }
        compareValues(path_, q, *ref, maxMessagesPerQuantity, messages);
    }
    for (const json& ref : reference.at("quantities"))
    {
        const auto ours = std::find_if(quantities_.begin(), quantities_.end(), [&](const Quantity& q) {
            return ref.at("name") == q.name && ref.at("at") == q.at;
        });
        if (ours == quantities_.end())
        {
            messages.push_back(path_ + ": " + label(ref.at("name"), ref.at("at"))
                               + ": in the reference, not computed by the test");
        }
    }
    return messages;
}

} // namespace fines::golden
