#pragma once
// The frame of every plain C++ executable's main(): whatever escapes the
// program ends as one line on stderr and an exit status, never as
// std::terminate. The exit statuses are the project's: 0 done, 1 bad input,
// 2 a failure at run time.
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

namespace fines::cli
{

enum ExitStatus : int
{
    exitDone = 0,
    exitBadInput = 1,
    exitRunFailed = 2
};

//- Runs body() and returns its status. An exception that escapes it is
//  reported as "program: what" and mapped to a status: std::logic_error
//  (invalid_argument, out_of_range, domain_error: what the user gave),
//  std::bad_alloc (an input too large for the machine) and any other
//  std::exception (a parser's) are bad input; std::runtime_error
//  (range_error, overflow_error: found while running) is a failure at run
//  time.
template<class Body>
int guardedMain(const char* program, Body&& body) noexcept
{
    try
    {
        return body();
    }
    catch (const std::bad_alloc&)
    {
        std::cerr << program << ": not enough memory for this input\n";
        return exitBadInput;
    }
    catch (const std::logic_error& e)
    {
        std::cerr << program << ": " << e.what() << '\n';
        return exitBadInput;
    }
    catch (const std::runtime_error& e)
    {
        std::cerr << program << ": " << e.what() << '\n';
        return exitRunFailed;
    }
    catch (const std::exception& e)
    {
        std::cerr << program << ": " << e.what() << '\n';
        return exitBadInput;
    }
    catch (...)
    {
        std::cerr << program << ": stopped by an exception that is not a std::exception\n";
        return exitRunFailed;
    }
}

} // namespace fines::cli
