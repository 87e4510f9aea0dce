#include "app/slider_format.hpp"

namespace marionette::app {

const char* angleSliderFormat(float value) {
    // "%.3f" rounds half away from zero only at ties: anything above -0.0005 prints as -0.000.
    // (A format without a conversion is printed as it is, and ImGui then skips rounding the
    // value to the format, which only matters for these near-zero values.)
    if (value <= 0.0f && value > -0.0005f) return "0.000 rad";
    return "%.3f rad";
}

}  // namespace marionette::app
