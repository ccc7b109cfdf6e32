# Reference numbers for tests/tradeoff/ssim_test.cpp: an independent SSIM (scikit-image 0.19.3, Debian 12
# python3-skimage). Not run by the tests; rerun by hand: /usr/bin/python3 tests/tradeoff/ssim_reference.py
import numpy as np
from skimage.metrics import structural_similarity
W, H = 48, 40
def reference():
    img = np.zeros((H, W, 3))
    for y in range(H):
        for x in range(W):
            img[y, x, 0] = 1.2 * x / 47.0
            img[y, x, 1] = y / 39.0 * 0.8 + 0.2 * ((x // 4 + y // 4) % 2)
            img[y, x, 2] = 0.5 + 0.5 * np.sin(0.7 * x) * np.cos(0.5 * y)
    return img.astype(np.float32)
def noisy(a):
    out = np.zeros((H, W, 3))
    for y in range(H):
        for x in range(W):
            for c in range(3):
                out[y, x, c] = float(a[y, x, c]) + 0.08 * np.sin(12.9898 * x + 78.233 * y + 1.3 * c)
    return out.astype(np.float32)
def blurred(a):
    out = np.zeros((H, W, 3))
    for y in range(H):
        for x in range(W):
            for c in range(3):
                s = 0.0
                for dy in (-1, 0, 1):
                    for dx in (-1, 0, 1):
                        s += float(a[min(max(y + dy, 0), H - 1), min(max(x + dx, 0), W - 1), c])
                out[y, x, c] = s / 9.0
    return out.astype(np.float32)
def contrast(a):
    return (0.6 * (a.astype(np.float64) - 0.5) + 0.55).astype(np.float32)
def lum(a):
    a = np.clip(a.astype(np.float64), 0.0, 1.0)
    return 0.2126 * a[..., 0] + 0.7152 * a[..., 1] + 0.0722 * a[..., 2]
a = reference()
for name, b in (("noisy", noisy(a)), ("blurred", blurred(a)), ("contrast", contrast(a))):
    s = structural_similarity(lum(a), lum(b), gaussian_weights=True, sigma=1.5, use_sample_covariance=False,
                              data_range=1.0)
    d = b.astype(np.float64) - a.astype(np.float64)
    rmse = np.sqrt(np.mean(d * d))
    print("%-8s ssim %.10f rmse %.10f max_abs %.10f mean_abs %.10f psnr %.10f" % (
        name, s, rmse, np.max(np.abs(d)), np.mean(np.abs(d)), 20 * np.log10(1.0 / rmse)))
