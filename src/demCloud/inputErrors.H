/*---------------------------------------------------------------------------*\
Namespace
    Foam::inputErrors

Description
    OpenFOAM aborts (SIGABRT, "FOAM aborting") where an input dictionary has
    a sub-dictionary in place of a value or a value in place of a
    sub-dictionary: primitiveEntry::dict() and dictionaryEntry::stream() end
    with abort(FatalIOError). While the case is read the project's
    applications make the errors thrown instead, and catch them in main()
    (inside it: leaving main destroys argList, whose destructor exits with
    status 0), ending the program with the error's own message and exit
    status 1, as a FatalIOError does:

        #include "setRootCase.H"
        inputErrors::throwWhileReading();
        try
        {
            ... read the case; a solver then calls
            inputErrors::exitWhileRunning() before its time loop
        }
        catch (Foam::error& err)
        {
            inputErrors::exitWith(err);
        }

    Header only: used by utilities that do not link libdemCloud.

\*---------------------------------------------------------------------------*/

#ifndef inputErrors_H
#define inputErrors_H

#include "error.H"

#include <cstdlib>

namespace Foam
{
namespace inputErrors
{

//- FatalError and FatalIOError (their exit and abort) throw from here on
inline void throwWhileReading()
{
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
}

//- They exit again (a run's failure detectors write their state and exit;
//  in parallel an exit ends every process)
inline void exitWhileRunning()
{
    FatalError.dontThrowExceptions();
    FatalIOError.dontThrowExceptions();
}

//- Prints the thrown error as OpenFOAM prints it and exits with status 1
[[noreturn]] inline void exitWith(error& err)
{
    err.dontThrowExceptions();
    if (IOerror* ioErr = dynamic_cast<IOerror*>(&err))
    {
        ioErr->exit();
    }
    err.exit();
    std::exit(1);  // error::exit does not return; the compiler does not know it
}

} // End namespace inputErrors
} // End namespace Foam

#endif
