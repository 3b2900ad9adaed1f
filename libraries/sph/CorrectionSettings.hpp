#pragma once
// CorrectionSettings: the ill-conditioning thresholds of the correction tensors
// (GradientCorrection.hpp, LaplacianCorrection.hpp explain each test and its fallback).
namespace gcsph::sph {

struct CorrectionSettings {
  // B fallback when lambda_min(Binv) < minEigenRatioB * trace(Binv)/3.
  double minEigenRatioB = 1e-3;
  // Bhat fallback when min|pivot| / max|entry| of the 6x6 system (11) < minPivotRatioBhat.
  double minPivotRatioBhat = 1e-5;
};

}  // namespace gcsph::sph
