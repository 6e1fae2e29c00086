// The valid range of every method's options, in one place. Each throws InputError starting with the
// method's name (see checks.hpp). validate(const DetectOptions&) is public, in brink/options.hpp.
#pragma once

#include "brink/exact.hpp"
#include "brink/methods.hpp"
#include "brink/options.hpp"

namespace brink {

void validate(const ExactOptions& options);
void validate(const MullerOptions& options);
void validate(const HeOptions& options);
void validate(const OrthmannOptions& options);
void validate(const MarroneOptions& options);

}  // namespace brink
