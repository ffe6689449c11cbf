#pragma once
// bind_function is public (the language calls pattern functions while it
// parses, through the command line's queries): <vermeer/kernel/function_binding.hpp>.

#include <vermeer/kernel/function_binding.hpp>
