//! Image metrics (FLIP, RMSE, PSNR) and golden-image checks
