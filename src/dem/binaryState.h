// The binary state codec of the project's restart files (DemSystem's state,
// the lattice's populations, lbmDem's checkpoint): raw doubles and integers
// in the machine's byte order, because a restart must continue bit for bit.
// A reader that runs out of bytes, or finds a count that cannot be, throws
// std::runtime_error naming the item it was reading, so that a truncated or
// foreign file is refused with a message instead of being read as garbage.
//
// Two openings of a block are in use, both checked on reading:
//     putTag/getTag: uint32 tag length, the tag, uint32 version, uint32
//         byteOrderMark, uint32 sizeof(double) (the lattice, the checkpoint);
//     putMagic/getMagic: a fixed 8-byte mark, then the version and the
//         byte-order mark are put by the caller (the DEM state).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace fines::binary
{

//- Written after every opening: the reader sees 0x01020304 only in the
//  writer's byte order
constexpr std::uint32_t byteOrderMark = 0x01020304u;

//- The expected count of getArray that takes any count
constexpr std::size_t anyCount = std::size_t(-1);

inline void putBytes(std::ostream& out, const void* data, std::size_t bytes)
{
    out.write(static_cast<const char*>(data), std::streamsize(bytes));
}

template<class T>
void put(std::ostream& out, const T& value)
{
    static_assert(std::is_trivially_copyable_v<T>);
    putBytes(out, &value, sizeof(T));
}

//- uint64 count, then the elements' bytes. The elements must be packed
//  scalars (Eigen's fixed vectors are, though not trivially copyable: the
//  caller asserts their size)
template<class T>
void putArray(std::ostream& out, const std::vector<T>& v)
{
    put<std::uint64_t>(out, v.size());
    putBytes(out, v.data(), v.size() * sizeof(T));
}

inline void getBytes(std::istream& in, void* data, std::size_t bytes, const std::string& what)
{
    in.read(static_cast<char*>(data), std::streamsize(bytes));
    if (!in || std::size_t(in.gcount()) != bytes)
    {
        throw std::runtime_error("the file ends early, reading " + what
                                 + ": truncated, or not a state of this kind");
    }
}

template<class T>
T get(std::istream& in, const std::string& what)
{
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    getBytes(in, &value, sizeof(T), what);
    return value;
}

//- An array of packed scalars (as putArray) of the expected count
//  (anyCount: any count up to a sanity limit of 2^40 bytes)
template<class T>
void getArray(std::istream& in, std::vector<T>& v, std::size_t expected, const std::string& what)
{
    const auto n = get<std::uint64_t>(in, what);
    if (expected != anyCount && n != expected)
    {
        throw std::runtime_error(what + " has " + std::to_string(n) + " entries, expected "
                                 + std::to_string(expected) + " (a corrupt file)");
    }
    if (n > (std::uint64_t(1) << 40) / sizeof(T))
    {
        throw std::runtime_error(what + " claims " + std::to_string(n)
                                 + " entries: a corrupt file or not a state of this kind");
    }
    v.resize(std::size_t(n));
    getBytes(in, v.data(), v.size() * sizeof(T), what);
}

//- The opening of a tagged block: tag, version, byte-order mark, sizeof(double)
inline void putTag(std::ostream& out, const std::string& tag, std::uint32_t version)
{
    put(out, std::uint32_t(tag.size()));
    putBytes(out, tag.data(), tag.size());
    put(out, version);
    put(out, byteOrderMark);
    put(out, std::uint32_t(sizeof(double)));
}

//- Reads and checks a tagged block's opening; returns its version, which
//  must be between 1 and newest. Throws std::runtime_error saying what was
//  expected.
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
        throw std::runtime_error(expected
                                 + " written on a machine of another byte order or "
                                   "double size; restart on the machine that wrote it");
    }
    if (version < 1 || version > newest)
    {
        throw std::runtime_error(expected + " of version " + std::to_string(version)
                                 + ", this build reads versions 1 to " + std::to_string(newest));
    }
    return version;
}

//- The opening of a block marked by 8 fixed bytes
inline void putMagic(std::ostream& out, const char (&magic)[8])
{
    putBytes(out, magic, sizeof magic);
}

//- Whether the next 8 bytes are magic; throws when the file ends first
inline bool getMagic(std::istream& in, const char (&magic)[8], const std::string& what)
{
    char found[8];
    getBytes(in, found, sizeof found, what);
    return std::memcmp(found, magic, sizeof found) == 0;
}

} // namespace fines::binary
