//! American track spectrum, vertical profile (docs/model.md section 7).
//!
//! `S_v(Omega) = k A_v Omega_c^2 / (Omega^2 (Omega^2 + Omega_c^2))` in cm^2/(rad/m), with the spatial
//! angular frequency `Omega = 2 pi / wavelength` (rad/m), `k = 0.25`, `Omega_c = 0.8245` rad/m and
//! `A_v` per FRA track class 1..6 (0.25 and the class table as in Zhai, *Vehicle-Track Coupled
//! Dynamics*, 2020, section 3.5, after Garg & Dukkipati 1984). The spectrum is **one-sided**: the
//! variance of the profile over a band is `int_{Omega_1}^{Omega_2} S_v dOmega` over positive
//! `Omega` only. Functions here return SI values: m^2/(rad/m) (1 cm^2 = 1e-4 m^2).

/// Roughness constants `A_v` (cm^2 rad/m) of classes 1 to 6.
pub(crate) const AMERICAN_A_V_CM2_RAD_PER_M: [f64; 6] =
    [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];

/// The constant `k` of the American vertical spectrum (-).
pub(crate) const AMERICAN_K: f64 = 0.25;

/// Cut-off spatial frequency `Omega_c` (rad/m).
pub(crate) const AMERICAN_OMEGA_C_RAD_PER_M: f64 = 0.8245;

/// cm^2 to m^2.
const CM2_TO_M2: f64 = 1e-4;

/// One-sided vertical-profile PSD of American class `class` (1..=6) at `omega` (rad/m), in
/// m^2/(rad/m). Returns 0 for a class outside 1..=6 (class 0 = no irregularity) or `omega <= 0`.
pub fn american_vertical_psd(class: u8, omega: f64) -> f64 {
    let Some(a_v) = class_roughness(class) else {
        return 0.0;
    };
    if omega.is_nan() || omega <= 0.0 {
        return 0.0;
    }
    let wc2 = AMERICAN_OMEGA_C_RAD_PER_M * AMERICAN_OMEGA_C_RAD_PER_M;
    let w2 = omega * omega;
    CM2_TO_M2 * AMERICAN_K * a_v * wc2 / (w2 * (w2 + wc2))
}

/// `A_v` (cm^2 rad/m) of class 1..=6, `None` otherwise.
pub fn class_roughness(class: u8) -> Option<f64> {
    match class {
        1..=6 => Some(AMERICAN_A_V_CM2_RAD_PER_M[usize::from(class) - 1]),
        _ => None,
    }
}

/// `int_lo^hi S dOmega` (m^2) by composite Simpson with `2 n` panels (only `+ - * /`, hence
/// bit-reproducible; on one frequency bin of the generator 8 panels are exact to a few 1e-9).
pub(crate) fn band_variance_simpson(class: u8, lo: f64, hi: f64, n: usize) -> f64 {
    if hi.is_nan() || lo.is_nan() || hi <= lo || n == 0 {
        return 0.0;
    }
    let panels = 2 * n;
    let h = (hi - lo) / panels as f64;
    let mut sum = american_vertical_psd(class, lo) + american_vertical_psd(class, hi);
    for i in 1..panels {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * american_vertical_psd(class, lo + i as f64 * h);
    }
    sum * h / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed-form band variance: S = k A [1/W^2 - 1/(W^2 + Wc^2)] integrates to
    /// k A [-1/W - atan(W/Wc)/Wc].
    fn exact_band_variance(class: u8, lo: f64, hi: f64) -> f64 {
        let a = CM2_TO_M2 * AMERICAN_K * class_roughness(class).unwrap();
        let wc = AMERICAN_OMEGA_C_RAD_PER_M;
        let f = |w: f64| -1.0 / w - (w / wc).atan() / wc;
        a * (f(hi) - f(lo))
    }

    #[test]
    fn formula_value_and_units() {
        // Class 6 at Omega = Omega_c: S = k A / (2 Omega_c^2) cm^2/(rad/m) = 0.25 * 0.0339 / (2 *
        // 0.8245^2) = 6.23345e-3 cm^2/(rad/m) = 6.23345e-7 m^2/(rad/m).
        let s = american_vertical_psd(6, 0.8245);
        let reference = 0.25 * 0.0339 / (2.0 * 0.8245 * 0.8245) * 1e-4;
        assert!((s / reference - 1.0).abs() < 1e-14, "{s}");
        assert!((s - 6.23345e-7).abs() < 1e-12);
        assert_eq!(american_vertical_psd(0, 1.0), 0.0);
        assert_eq!(american_vertical_psd(7, 1.0), 0.0);
        assert_eq!(american_vertical_psd(3, 0.0), 0.0);
        // Rougher class -> larger PSD.
        for c in 1..6u8 {
            assert!(american_vertical_psd(c, 0.5) > american_vertical_psd(c + 1, 0.5));
        }
    }

    #[test]
    fn simpson_band_variance_matches_the_closed_form() {
        // One frequency bin of a 819 m period (dOmega = 7.7e-3 rad/m) at the band's low edge with
        // the 8 panels the generator uses: Simpson's error h^4 f^(4) / 180 with f ~ 1/W^2
        // (f^(4)/f = 120/W^4) is (h/W)^4 * 2/3 = 2.7e-9 for h = 9.6e-4, W = 0.1257. Wide bands with
        // many panels are exact to 1e-10.
        let cases = [
            (0.1257, 0.1257 + 7.7e-3, 4, 4e-9),
            (1.0, 2.0, 400, 1e-10),
            (0.1257, 12.566, 40_000, 1e-10),
        ];
        for &(lo, hi, n, tol) in &cases {
            let q = band_variance_simpson(6, lo, hi, n);
            let e = exact_band_variance(6, lo, hi);
            assert!((q / e - 1.0).abs() < tol, "[{lo}, {hi}]: {q} vs {e}");
        }
    }
}
