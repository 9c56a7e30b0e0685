// The model parameters: the table of names, units and ranges, the radius-scaled defaults, and the
// validation that every public entry point runs before a parameter set is used.
#pragma once

#include <sandwater/sandwater.h>

#include <string>

namespace sw {

struct ParamDesc {
    const char* name;
    const char* unit;
    const char* description;
    float minValue, maxValue;
    size_t offset;  // into swModelParams
};

uint32_t paramCount();
const ParamDesc& paramDesc(uint32_t index);
const ParamDesc* findParam(const char* name);

swModelParams defaultParams(float particleRadius);

/// Checks every value's range and the cross constraints for a world of base radius R.
/// On failure returns the error code and fills `message`.
swResult validateParams(const swModelParams& p, float particleRadius, std::string& message);

}  // namespace sw

namespace sw {
float getParam(const swModelParams& p, const ParamDesc& d);
void setParam(swModelParams& p, const ParamDesc& d, float value);
}  // namespace sw
