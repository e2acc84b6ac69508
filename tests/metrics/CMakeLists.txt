# Metrics tests: PSNR / SSIM / masks / heat maps on hand-made image pairs (CPU only).
luster_add_test(metrics_tests
  SOURCES test_metrics.cpp test_regions.cpp
  LIBS luster_metrics
  LABELS metrics)
