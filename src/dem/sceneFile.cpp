#include "dem/sceneFile.h"

#include <fstream>
#include <sstream>

namespace fines::dem
{

namespace
{

std::string typeName(const nlohmann::json& v)
{
    if (v.is_string()) return "the text \"" + v.get<std::string>() + "\"";
    return std::string("a ") + v.type_name() + " (" + v.dump() + ")";
}

} // namespace

SceneSection::SceneSection(std::string file, std::string path, const nlohmann::json& object)
    : file_(std::move(file)), path_(std::move(path)), object_(&object)
{
    if (!object.is_object())
    {
        throw SceneError(file_ + ": " + (path_.empty() ? "the file" : path_)
                         + ": expected an object { ... }, got " + typeName(object));
    }
}

nlohmann::json SceneSection::parseFile(const std::string& file)
{
    std::ifstream in(file);
    if (!in)
    {
        throw SceneError(file + ": cannot open the scene file");
    }
    try
    {
        return nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/true);
    }
    catch (const nlohmann::json::exception& e)
    {
        throw SceneError(file + ": not valid JSON: " + e.what());
    }
}

std::string SceneSection::keyPath(const std::string& key) const
{
    return path_.empty() ? key : path_ + "." + key;
}

void SceneSection::fail(const std::string& key, const std::string& message) const
{
    throw SceneError(file_ + ": " + keyPath(key) + ": " + message);
}

bool SceneSection::has(const std::string& key) const
{
    return object_->contains(key);
}

const nlohmann::json& SceneSection::value(const std::string& key) const
{
    const auto it = object_->find(key);
    if (it == object_->end()) fail(key, "missing");
    return *it;
}

SceneSection SceneSection::section(const std::string& key) const
{
    const nlohmann::json& v = value(key);
    if (!v.is_object()) fail(key, "expected an object { ... }, got " + typeName(v));
    return SceneSection(file_, keyPath(key), v);
}

std::optional<SceneSection> SceneSection::optionalSection(const std::string& key) const
{
    if (!has(key)) return std::nullopt;
    const nlohmann::json& v = value(key);
    if (v.is_boolean() && !v.get<bool>()) return std::nullopt;
    return section(key);
}

double SceneSection::number(const std::string& key, const std::string& what) const
{
    const nlohmann::json& v = value(key);
    if (!v.is_number()) fail(key, "expected a number (" + what + "), got " + typeName(v));
    return v.get<double>();
}

double SceneSection::number(const std::string& key, const std::string& what, double fallback) const
{
    return has(key) ? number(key, what) : fallback;
}

double SceneSection::positive(const std::string& key, const std::string& what) const
{
    const double x = number(key, what);
    if (!(x > 0.0))
    {
        std::ostringstream msg;
        msg << "expected a positive number (" << what << "), got " << x;
        fail(key, msg.str());
    }
    return x;
}

double SceneSection::positive(const std::string& key, const std::string& what,
                              double fallback) const
{
    return has(key) ? positive(key, what) : fallback;
}

double SceneSection::nonNegative(const std::string& key, const std::string& what,
                                 double fallback) const
{
    if (!has(key)) return fallback;
    const double x = number(key, what);
    if (x < 0.0)
    {
        std::ostringstream msg;
        msg << "expected a number not below zero (" << what << "), got " << x;
        fail(key, msg.str());
    }
    return x;
}

long SceneSection::integer(const std::string& key, const std::string& what) const
{
    const nlohmann::json& v = value(key);
    if (!v.is_number_integer())
        fail(key, "expected a whole number (" + what + "), got " + typeName(v));
    return v.get<long>();
}

bool SceneSection::boolean(const std::string& key, bool fallback) const
{
    if (!has(key)) return fallback;
    const nlohmann::json& v = value(key);
    if (!v.is_boolean()) fail(key, "expected true or false, got " + typeName(v));
    return v.get<bool>();
}

std::string SceneSection::word(const std::string& key,
                               std::initializer_list<const char*> allowed) const
{
    const nlohmann::json& v = value(key);
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    if (!v.is_string()) fail(key, "expected one of " + list + ", got " + typeName(v));
    const std::string w = v.get<std::string>();
    for (const char* a : allowed)
    {
        if (w == a) return w;
    }
    fail(key, "expected one of " + list + ", got \"" + w + "\"");
}

Eigen::Vector3d SceneSection::vector(const std::string& key, const std::string& what) const
{
    const nlohmann::json& v = value(key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number()
        || !v[2].is_number())
    {
        fail(key, "expected three numbers [x, y, z] (" + what + "), got " + typeName(v));
    }
    return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

Eigen::Vector3d SceneSection::vector(const std::string& key, const std::string& what,
                                     const Eigen::Vector3d& fallback) const
{
    return has(key) ? vector(key, what) : fallback;
}

std::size_t SceneSection::arraySize(const std::string& key) const
{
    const nlohmann::json& v = value(key);
    if (!v.is_array()) fail(key, "expected an array [ ... ], got " + typeName(v));
    return v.size();
}

SceneSection SceneSection::element(const std::string& key, std::size_t index) const
{
    const nlohmann::json& v = value(key).at(index);
    const std::string path = keyPath(key) + "[" + std::to_string(index) + "]";
    if (!v.is_object())
    {
        throw SceneError(file_ + ": " + path + ": expected an object { ... }, got " + typeName(v));
    }
    return SceneSection(file_, path, v);
}

std::string SceneSection::oneOf(std::initializer_list<const char*> keys) const
{
    std::string found, list;
    for (const char* k : keys)
    {
        list += (list.empty() ? "" : " or ") + std::string(k);
        if (!has(k)) continue;
        if (!found.empty())
        {
            throw SceneError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + "give " + found
                             + " or " + k + ", not both");
        }
        found = k;
    }
    if (found.empty())
    {
        throw SceneError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + "missing " + list);
    }
    return found;
}

void SceneSection::allowOnly(std::initializer_list<const char*> keys) const
{
    for (const auto& item : object_->items())
    {
        bool known = false;
        std::string list;
        for (const char* k : keys)
        {
            known = known || item.key() == k;
            list += (list.empty() ? "" : ", ") + std::string(k);
        }
        if (!known) fail(item.key(), "unknown key (valid here: " + list + ")");
    }
}

} // namespace fines::dem
