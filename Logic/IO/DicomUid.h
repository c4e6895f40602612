#pragma once
/// Deterministic DICOM UIDs: "2.25." followed by the decimal value of a 128-bit hash of a
/// seed text (the UUID-derived root of PS3.5 B.2), so the sample study is the same on
/// every run and every machine.
#include <string>

namespace tv {
std::string uidFromSeed(const std::string& seed);
}
