// The printf format of an angle slider. ImGui prints the value itself with "%.3f rad", and a
// tiny negative angle (-0.0001, or -0.0 after a reset) then reads "-0.000 rad". Such values
// get a format with the number written out instead, "0.000 rad": no sign, same width.
#pragma once

namespace marionette::app {

// `value` in radians; the result is a static string, for ImGui::SliderFloat's format.
const char* angleSliderFormat(float value);

}  // namespace marionette::app
