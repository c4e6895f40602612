#pragma once
/// Registers DCMTK's decoders (JPEG baseline/extended/lossless, JPEG-LS, RLE) and the
/// encoders the sample writer uses, once per process. Safe to call from any thread.
namespace tv {
void registerDicomCodecs();
}
