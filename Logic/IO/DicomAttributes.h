#pragma once
/// Small typed accessors over DCMTK items, so callers read attributes in one line each.
#include <dcmtk/dcmdata/dcitem.h>
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tv::dicom {

/// The attribute's text, trailing padding removed, always valid UTF-8 (see validUtf8).
std::string getString(DcmItem& item, const DcmTagKey& tag, const std::string& fallback = "");
/// A short attribute (UI, CS: at most `maxBytes`) of a dataset that may have been read only in
/// part: "" - without loading the value - when its length field promises more. A file cut
/// short keeps the element it broke off in with the length its header claims (a 332-byte file
/// claiming an 872 MB SOPClassUID was found by tv_fuzz_rtstruct); loading it would allocate
/// and clear that much before finding the file ends.
std::string getShortString(DcmItem& item, const DcmTagKey& tag, std::uint32_t maxBytes = 64);
/// `text` with every byte that is not part of a valid UTF-8 sequence written as "\xHH":
/// what the SpecificCharacterSet conversion could not convert stays visible, and JSON
/// output never meets invalid UTF-8.
std::string validUtf8(const std::string& text);
std::optional<double> getDouble(DcmItem& item, const DcmTagKey& tag, unsigned long pos = 0);
std::optional<long> getInt(DcmItem& item, const DcmTagKey& tag);
/// All values of a multi-valued decimal attribute (DS/FD), empty if absent.
std::vector<double> getDoubles(DcmItem& item, const DcmTagKey& tag);
/// First item of a sequence nested in `item`, or nullptr.
DcmItem* firstItem(DcmItem& item, const DcmTagKey& sequence);
DcmItem* itemAt(DcmItem& item, const DcmTagKey& sequence, unsigned long index);

/// A decimal string (DS) value: at most 16 characters, as many significant digits as fit.
std::string decimalText(double value);

/// Seconds since an arbitrary epoch from DICOM DA (YYYYMMDD) and TM (HHMMSS.FFFFFF).
std::optional<double> secondsOf(const std::string& date, const std::string& time);

} // namespace tv::dicom
