#pragma once
// What the plain executables' command lines share on top of CLI11: the
// OpenFOAM-style single-dash long options (-case, -restart, -help) and the
// validators whose messages say what a value must be.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fines::cli
{

//- The arguments after the program name, with each single-dash long option
//  ("-case", "-restart=x") written with two dashes when the app declares that
//  long option: CLI11 declares long options with two dashes only, and the
//  project's tools take OpenFOAM's single dash as well. Anything else (a
//  negative number, a short option, an unknown name) is left for CLI11.
inline std::vector<std::string> withDoubleDashes(const CLI::App& app, std::vector<std::string> args)
{
    for (std::string& arg : args)
    {
        if (arg.size() < 3 || arg[0] != '-' || arg[1] == '-') continue;
        const std::string name = arg.substr(1, arg.find('=') - 1);
        const CLI::Option* option = app.get_option_no_throw("--" + name);
        if (option
            && std::find(option->get_lnames().begin(), option->get_lnames().end(), name)
                   != option->get_lnames().end())
        {
            arg = "-" + arg;
        }
    }
    return args;
}

//- --help with the program's own usage line(s) first, then its description
//  (CLI11 puts its generated usage after the description)
class UsageFirst : public CLI::Formatter
{
  public:
    explicit UsageFirst(std::string usage) : usage_(std::move(usage)) {}

    std::string make_description(const CLI::App* app) const override
    {
        return usage_ + "\n" + CLI::Formatter::make_description(app);
    }

    std::string make_usage(const CLI::App*, std::string) const override { return "\n"; }

  private:
    std::string usage_;
};

//- Gives app's --help the usage line(s) usage ("Usage: tool <file> [options]")
inline void setUsage(CLI::App& app, const std::string& usage)
{
    app.formatter(std::make_shared<UsageFirst>(usage));
}

//- Parse argv[1..argc) into app, the single-dash long options included.
//  Throws what CLI::App::parse throws (CLI::CallForHelp for --help)
inline void parse(CLI::App& app, int argc, const char* const argv[])
{
    std::vector<std::string> args =
        withDoubleDashes(app, std::vector<std::string>(argv + std::min(argc, 1), argv + argc));
    // CLI11 takes a vector of arguments last first
    std::reverse(args.begin(), args.end());
    app.parse(args);
}

//- An option whose value is read by std::stod, as the scene files' numbers
//  are: CLI11 reads a double through long double, which can round its last
//  bit differently. Give it a validator (finiteNumber, positiveNumber)
inline CLI::Option* addNumber(CLI::App& app, const std::string& name, double& value,
                              const std::string& description)
{
    return app.add_option_function<std::string>(
        name, [&value](const std::string& text) { value = std::stod(text); }, description);
}

//- A number as the whole text, or nothing
inline bool readNumber(const std::string& text, double& value)
{
    if (text.empty()) return false;
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size();
}

//- The message of a rejected value: "expected <what>, got '<text>'"
inline std::string expected(const std::string& what, const std::string& text)
{
    return "expected " + what + ", got '" + text + "'";
}

//- A finite number; what: what it stands for ("a radius in m")
inline CLI::Validator finiteNumber(const std::string& what)
{
    return CLI::Validator(
        [what](std::string& text) {
            double x = 0.0;
            return readNumber(text, x) && std::isfinite(x) ? std::string() : expected(what, text);
        },
        "");
}

//- A finite number above zero
inline CLI::Validator positiveNumber(const std::string& what)
{
    return CLI::Validator(
        [what](std::string& text) {
            double x = 0.0;
            return readNumber(text, x) && std::isfinite(x) && x > 0.0 ? std::string()
                                                                      : expected(what, text);
        },
        "");
}

//- A whole number (as std::stol reads it, the whole text)
inline CLI::Validator wholeNumber(const std::string& what)
{
    return CLI::Validator(
        [what](std::string& text) {
            char* end = nullptr;
            errno = 0;
            (void)std::strtol(text.c_str(), &end, 10);
            const bool ok = !text.empty() && end == text.c_str() + text.size() && errno == 0;
            return ok ? std::string() : expected(what, text);
        },
        "");
}

} // namespace fines::cli
