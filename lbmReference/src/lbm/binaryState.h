// Binary state files of the lattice Boltzmann reference (the lattice's
// populations, lbmDem's checkpoint): raw doubles and integers in the
// machine's byte order, each block opened by a tag, a version and a check of
// the byte order and the size of a double, so that a file from another
// machine or an older format is refused with a message instead of being read
// as garbage. Raw doubles, because a restart must continue bit for bit.
#pragma once

#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace fines::lbm::binary
{

//- Written after every tag: the reader sees 0x01020304 only in the writer's
//  byte order
constexpr std::uint32_t byteOrderMark = 0x01020304u;

template<class T>
void put(std::ostream& out, const T& value)
{
    static_assert(std::is_trivially_copyable_v<T>);
    out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template<class T>
T get(std::istream& in, const std::string& what)
{
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    if (!in.read(reinterpret_cast<char*>(&value), sizeof(T)))
    {
        throw std::runtime_error("the state ends early, reading " + what);
    }
    return value;
}

//- The opening of a block: tag, version, byte-order mark, sizeof(double)
inline void putTag(std::ostream& out, const std::string& tag, std::uint32_t version)
{
    put(out, std::uint32_t(tag.size()));
    out.write(tag.data(), std::streamsize(tag.size()));
    put(out, version);
    put(out, byteOrderMark);
    put(out, std::uint32_t(sizeof(double)));
}

//- Reads and checks a block's opening; returns its version, which must be
//  between 1 and newest. Throws std::runtime_error saying what was expected.
inline std::uint32_t getTag(std::istream& in, const std::string& tag, std::uint32_t newest)
{
    const std::string expected = "a '" + tag + "' block";
    std::uint32_t length = 0;
    if (!in.read(reinterpret_cast<char*>(&length), sizeof length) || length != tag.size())
    {
        throw std::runtime_error("expected " + expected + ", found something else");
    }
    std::string found(length, '\0');
    if (!in.read(found.data(), std::streamsize(length)) || found != tag)
    {
        throw std::runtime_error("expected " + expected + ", found '" + found + "'");
    }
    const auto version = get<std::uint32_t>(in, tag + " version");
    const auto mark = get<std::uint32_t>(in, tag + " byte-order mark");
    const auto doubleSize = get<std::uint32_t>(in, tag + " size of a double");
    if (mark != byteOrderMark || doubleSize != sizeof(double))
    {
        throw std::runtime_error(expected + " written on a machine of another byte order or "
                                            "double size; restart on the machine that wrote it");
    }
    if (version < 1 || version > newest)
    {
        throw std::runtime_error(expected + " of version " + std::to_string(version)
                                 + ", this build reads versions 1 to "
                                 + std::to_string(newest));
    }
    return version;
}

} // namespace fines::lbm::binary
