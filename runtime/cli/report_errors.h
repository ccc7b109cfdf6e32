// How a command reports the errors that end it, and the exit code each gives: one ladder for every
// command that renders, plots or sweeps (docs/rendering.md: 0, 1 for a bad scene or material, 2 for usage
// errors).
#pragma once
#include <iostream>
#include <stdexcept>

#include "runtime/cli/commands.h"
#include "runtime/scene/scene_error.h"

namespace lobe {

// Runs `body` (which returns the exit code) and turns what it throws into a message and a code: a
// scene error as the scene reader wrote it ("FILE:LINE:COL: error: ..."), any other runtime error
// (image I/O, a limit, a module that cannot be loaded) and an invalid argument as "lobe: error: ...".
template <class Body> int run_reporting_errors(Body&& body, int invalid_argument_exit = kExitErrors) {
    try {
        return body();
    } catch (const SceneError& e) {
        std::cerr << e.what() << "\n";
        return kExitErrors;
    } catch (const std::runtime_error& e) {
        std::cerr << "lobe: error: " << e.what() << "\n";
        return kExitErrors;
    } catch (const std::invalid_argument& e) {
        std::cerr << "lobe: error: " << e.what() << "\n";
        return invalid_argument_exit;
    }
}

} // namespace lobe
