#pragma once
namespace gr {
inline constexpr const char* version = "0.1.0";
}
