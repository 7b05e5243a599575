// Reading the project's JSON scene files with errors that name the file, the
// key and what was expected. Shared by every reader of a scene (the DEM driver
// and the lattice Boltzmann reference).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>

namespace fines::dem
{

//- Bad input in a scene file; the message starts with "file: key: "
struct SceneError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

//- A JSON object of a scene file together with where it is, for messages
class SceneSection
{
  public:
    SceneSection(std::string file, std::string path, const nlohmann::json& object);

    //- The whole file, parsed; throws SceneError when it cannot be read
    static nlohmann::json parseFile(const std::string& file);

    bool has(const std::string& key) const;

    //- Sub-object, required or optional
    SceneSection section(const std::string& key) const;
    std::optional<SceneSection> optionalSection(const std::string& key) const;

    //- A number; "what" says what it is and its unit, for the message
    double number(const std::string& key, const std::string& what) const;
    double number(const std::string& key, const std::string& what, double fallback) const;
    //- A number that must be positive (or not negative)
    double positive(const std::string& key, const std::string& what) const;
    double positive(const std::string& key, const std::string& what, double fallback) const;
    double nonNegative(const std::string& key, const std::string& what, double fallback) const;

    long integer(const std::string& key, const std::string& what) const;
    bool boolean(const std::string& key, bool fallback) const;
    std::string word(const std::string& key, std::initializer_list<const char*> allowed) const;
    Eigen::Vector3d vector(const std::string& key, const std::string& what) const;
    Eigen::Vector3d vector(const std::string& key, const std::string& what,
                           const Eigen::Vector3d& fallback) const;

    //- Elements of an array of objects
    std::size_t arraySize(const std::string& key) const;
    SceneSection element(const std::string& key, std::size_t index) const;

    //- Exactly one of the keys must be present; returns it
    std::string oneOf(std::initializer_list<const char*> keys) const;

    //- Rejects keys that are not in the list (misspellings)
    void allowOnly(std::initializer_list<const char*> keys) const;

    //- "file: path.key: message"
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;

    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    const nlohmann::json& json() const { return *object_; }

  private:
    std::string keyPath(const std::string& key) const;
    const nlohmann::json& value(const std::string& key) const;

    std::string file_;
    std::string path_;
    const nlohmann::json* object_;
};

} // namespace fines::dem
