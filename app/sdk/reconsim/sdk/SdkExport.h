#pragma once

// Symbols of the SDK library are public (the whole library is the API), so this
// only documents which classes plugins link against.
#define RECONSIM_SDK_EXPORT __attribute__((visibility("default")))
