//! Stiffness of one meshing tooth pair by the potential energy method.
//!
//! 1/k = 1/k_h + sum over both teeth of (1/k_b + 1/k_s + 1/k_a + 1/k_f) (Yang & Lin 1987; Tian 2004;
//! Wu, Zuo & Parey, J. Sound Vib. 317 (2008) 608-624):
//! - Hertz: k_h = pi E L / (4 (1 - nu^2)).
//! - The tooth is a cantilever on the base circle. A point of the involute is labelled by the angle
//!   `a` of its base-circle tangent point measured from the tooth centre line; the section there has
//!   half thickness h_x = r_b S(a), S(a) = sin a + (alpha2 - a) cos a, sits at height
//!   y = r_b Y(a), Y(a) = cos a - (alpha2 - a) sin a, and dy = r_b (alpha2 - a) cos a da. A contact
//!   whose force makes the angle alpha1 with the normal to the centre line lies at a = -alpha1 and
//!   gives the moment M = F r_b (1 - cos alpha1 Y(a)). Then
//!   1/k_b = int 3 (1 - cos alpha1 Y)^2 (alpha2 - a) cos a / (2 E L S^3) da,
//!   1/k_s = int 1.2 (1 + nu) cos^2 alpha1 (alpha2 - a) cos a / (E L S) da,
//!   1/k_a = int sin^2 alpha1 (alpha2 - a) cos a / (2 E L S) da,
//!   from a = -alpha1 to the root. Because (1 - c Y)^2 = 1 - 2 c Y + c^2 Y^2, every integral is a
//!   combination of four section moments (int w/S^3, int w Y/S^3, int w Y^2/S^3, int w/S) that do not
//!   depend on alpha1: [`SectionMoments`].
//! - Where the root circle is below the base circle (z < about 42 at 20 deg) the tooth continues
//!   below the base circle as a straight beam of half thickness r_b sin(alpha2) down to the root
//!   circle (Chen & Shao 2011; Ma et al. 2015). Its moments are closed form: with eta = y / r_b,
//!   int d eta / S^3, int eta d eta / S^3, int eta^2 d eta / S^3, int d eta / S.
//! - Fillet foundation (Sainsot, Velex & Duverger, J. Mech. Des. 126 (2004) 748):
//!   1/k_f = cos^2 alpha1 / (E L) [L* (u_f/S_f)^2 + M* (u_f/S_f) + P* (1 + Q* tan^2 alpha1)], with
//!   u_f = r_b / cos alpha1 - r_f the distance from the root circle to where the load line crosses
//!   the centre line, S_f = 2 r_f theta_f, and the fitted coefficients X* of docs/model.md section 3.
//!
//! Quadrature: the integrands are smooth in `a`. Writing them in the radius instead would give an
//! integrable 1/sqrt(r - r_b) singularity at the base circle (dr/da vanishes there); in `a` that is
//! the harmless factor (alpha2 - a). At the tooth tip S stays positive because pointed teeth are
//! refused by the geometry check (a pointed tip makes 1/S^3 non-integrable). Gauss–Legendre nodes are
//! interior, so no endpoint is ever evaluated, and the integrals are split where the crack changes
//! the section (the integrand has a kink there).
//!
//! All compliances here are "per unit width times E": the actual compliance is c / (E L).

use std::ops::{Add, AddAssign};

use super::geometry::{PairGeometry, WheelGeometry};
use super::quadrature::GaussLegendre;

/// Normalised half thickness S(a) = h_x / r_b of the involute section labelled by `a`.
pub(crate) fn half_thickness(alpha2: f64, a: f64) -> f64 {
    a.sin() + (alpha2 - a) * a.cos()
}

/// Normalised height Y(a) = y / r_b of that section above the wheel centre.
pub(crate) fn height(alpha2: f64, a: f64) -> f64 {
    a.cos() - (alpha2 - a) * a.sin()
}

/// Section moments of a tooth between a section and the root (dimensionless, see module docs):
/// b0 = int w / S^3, b1 = int w Y / S^3, b2 = int w Y^2 / S^3, a = int w / S, with w da = dy / r_b.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct SectionMoments {
    /// int w / S^3.
    pub b0: f64,
    /// int w Y / S^3.
    pub b1: f64,
    /// int w Y^2 / S^3.
    pub b2: f64,
    /// int w / S.
    pub a: f64,
}

impl AddAssign for SectionMoments {
    fn add_assign(&mut self, o: Self) {
        self.b0 += o.b0;
        self.b1 += o.b1;
        self.b2 += o.b2;
        self.a += o.a;
    }
}

impl Add for SectionMoments {
    type Output = Self;
    fn add(mut self, o: Self) -> Self {
        self += o;
        self
    }
}

/// Bending + shear + axial compliance of a tooth loaded at load angle `alpha1`, per unit width
/// times E: 3/2 (b0 - 2 c b1 + c^2 b2) + (1.2 (1 + nu) c^2 + s^2 / 2) a, c = cos alpha1, s = sin alpha1.
pub(crate) fn tooth_compliance(m: &SectionMoments, alpha1: f64, poisson: f64) -> f64 {
    let (s, c) = alpha1.sin_cos();
    1.5 * (m.b0 - 2.0 * c * m.b1 + c * c * m.b2)
        + (1.2 * (1.0 + poisson) * c * c + 0.5 * s * s) * m.a
}

/// Hertz contact compliance per unit width times E: 4 (1 - nu^2) / pi.
pub(crate) fn hertz_compliance(poisson: f64) -> f64 {
    4.0 * (1.0 - poisson * poisson) / std::f64::consts::PI
}

/// A cracked tooth section law (Tian 2004; Chen & Shao 2011): sections with h_x > h_q carry
/// thickness h_x + h_q instead of 2 h_x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CrackedSection {
    /// h_q / r_b: distance of the crack tip from the centre line, normalised.
    pub h: f64,
    /// Involute label a_g above which (towards the root) sections are weakened: S(a_g) = h, or the
    /// tip label when the whole involute is wider than h_q.
    pub alpha_g: f64,
}

/// One tooth as a non-uniform cantilever: the involute part from the tip down to the base circle
/// (or the root circle when that is higher) and the straight part from the base to the root circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothBeam {
    alpha2: f64,
    /// Label of the lowest involute section (alpha2 if the straight segment exists).
    alpha_root: f64,
    /// Label of the tip section.
    alpha_tip: f64,
    /// Straight segment eta range (eta_root, eta_base), if the root is below the base circle.
    straight: Option<(f64, f64)>,
    crack: Option<CrackedSection>,
}

impl ToothBeam {
    /// The healthy tooth of `w`.
    pub fn healthy(w: &WheelGeometry) -> Self {
        let (rb, rf) = (w.base_radius_m, w.root_radius_m);
        let alpha2 = w.base_half_angle_rad;
        let (alpha_root, straight) = if rf < rb {
            let hb = rb * alpha2.sin();
            let eta_root = (rf * rf - hb * hb).sqrt() / rb;
            (alpha2, Some((eta_root, alpha2.cos())))
        } else {
            (alpha2 - ((rf / rb).powi(2) - 1.0).sqrt(), None)
        };
        let alpha_tip = alpha2 - ((w.tip_radius_m / rb).powi(2) - 1.0).sqrt();
        Self {
            alpha2,
            alpha_root,
            alpha_tip,
            straight,
            crack: None,
        }
    }

    /// Normalised half thickness h_c / r_b at the root, where a root crack starts.
    pub(crate) fn root_half_thickness(&self) -> f64 {
        match self.straight {
            Some(_) => self.alpha2.sin(),
            None => half_thickness(self.alpha2, self.alpha_root),
        }
    }

    /// The same tooth with a root crack whose tip lies `h` (= h_q / r_b, 0 < h < h_c / r_b) from the
    /// centre line.
    pub fn with_crack(self, h: f64) -> Self {
        let s = |a| half_thickness(self.alpha2, a);
        let alpha_g = if s(self.alpha_tip) >= h {
            self.alpha_tip
        } else {
            // S rises from the tip to a = 0 and falls from there to the root; the weakened
            // sections are [a_g, root] with S(a_g) = h on the rising branch.
            let (mut lo, mut hi) = (self.alpha_tip, self.alpha_root.min(0.0));
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if s(mid) < h {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        Self {
            crack: Some(CrackedSection { h, alpha_g }),
            ..self
        }
    }

    /// Label of the lowest involute section.
    pub fn alpha_root(&self) -> f64 {
        self.alpha_root
    }

    /// Label of the tip section.
    pub fn alpha_tip(&self) -> f64 {
        self.alpha_tip
    }

    /// Moments of the involute part over [lo, hi] with one `rule` per piece (split at a_g).
    fn involute_moments(&self, lo: f64, hi: f64, rule: &GaussLegendre) -> SectionMoments {
        match self.crack {
            Some(c) if lo < c.alpha_g && c.alpha_g < hi => {
                self.piece(lo, c.alpha_g, None, rule) + self.piece(c.alpha_g, hi, Some(c.h), rule)
            }
            Some(c) if lo >= c.alpha_g => self.piece(lo, hi, Some(c.h), rule),
            _ => self.piece(lo, hi, None, rule),
        }
    }

    /// One smooth piece: healthy sections (`crack_h = None`) or weakened ones, S_eff = (S + h)/2.
    fn piece(
        &self,
        lo: f64,
        hi: f64,
        crack_h: Option<f64>,
        rule: &GaussLegendre,
    ) -> SectionMoments {
        let mut m = SectionMoments::default();
        let alpha2 = self.alpha2;
        rule.for_each_node(lo, hi, |a, wq| {
            let s = half_thickness(alpha2, a);
            let se = crack_h.map_or(s, |h| 0.5 * (s + h));
            let y = height(alpha2, a);
            let w = wq * (alpha2 - a) * a.cos();
            let inv_s3 = 1.0 / (se * se * se);
            m.b0 += w * inv_s3;
            m.b1 += w * y * inv_s3;
            m.b2 += w * y * y * inv_s3;
            m.a += w / se;
        });
        m
    }

    /// Closed-form moments of the straight segment below the base circle (zero if none).
    pub(crate) fn root_moments(&self) -> SectionMoments {
        let Some((e0, e1)) = self.straight else {
            return SectionMoments::default();
        };
        let s = self.alpha2.sin();
        let se = self.crack.map_or(s, |c| 0.5 * (s + c.h));
        let inv_s3 = 1.0 / (se * se * se);
        SectionMoments {
            b0: (e1 - e0) * inv_s3,
            b1: 0.5 * (e1 * e1 - e0 * e0) * inv_s3,
            b2: (e1 * e1 * e1 - e0 * e0 * e0) / 3.0 * inv_s3,
            a: (e1 - e0) / se,
        }
    }

    /// Involute moments over [lo, hi] cut into equal cells no wider than `max_cell`.
    fn cells(&self, lo: f64, hi: f64, rule: &GaussLegendre, max_cell: f64) -> SectionMoments {
        let span = hi - lo;
        let n = (span / max_cell).ceil().clamp(1.0, 1e6) as usize;
        let width = span / n as f64;
        let mut m = SectionMoments::default();
        for i in 0..n {
            let a = lo + width * i as f64;
            let b = if i + 1 == n { hi } else { a + width };
            m += self.involute_moments(a, b, rule);
        }
        m
    }

    /// Moments from the section `lo` (the contact point, lo = -alpha1) down to the root.
    pub(crate) fn moments_from(
        &self,
        lo: f64,
        rule: &GaussLegendre,
        max_cell: f64,
    ) -> SectionMoments {
        self.root_moments() + self.cells(lo, self.alpha_root, rule, max_cell)
    }

    /// [`Self::moments_from`] for every entry of `lows` (monotonic), accumulated from the root side
    /// so that each cell between neighbouring contact points is integrated once.
    pub(crate) fn moments_along(
        &self,
        lows: &[f64],
        rule: &GaussLegendre,
        max_cell: f64,
    ) -> Vec<SectionMoments> {
        let n = lows.len();
        let mut out = vec![SectionMoments::default(); n];
        let root_first = n > 0 && lows[0] >= lows[n - 1];
        let mut acc = self.root_moments();
        let mut hi = self.alpha_root;
        for step in 0..n {
            let j = if root_first { step } else { n - 1 - step };
            acc += self.cells(lows[j], hi, rule, max_cell);
            out[j] = acc;
            hi = lows[j];
        }
        out
    }
}

/// Sainsot's fillet-foundation compliance of one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fillet {
    l: f64,
    m: f64,
    p: f64,
    q: f64,
    base_radius_m: f64,
    root_radius_m: f64,
    s_f: f64,
}

/// Coefficients A..F of X* = A/theta_f^2 + B h_f^2 + C h_f/theta_f + D/theta_f + E h_f + F for
/// X* = L*, M*, P*, Q* (Sainsot, Velex & Duverger 2004, as tabulated in docs/model.md section 3).
const SAINSOT: [[f64; 6]; 4] = [
    [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
    [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
    [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
    [
        -6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904,
    ],
];

impl Fillet {
    /// The fillet foundation of `w` (h_f = r_f / r_int, theta_f the half tooth angle at the root).
    pub(crate) fn new(w: &WheelGeometry) -> Self {
        let hf = w.root_radius_m / w.bore_radius_m;
        let th = w.root_half_angle_rad;
        let x = |c: &[f64; 6]| {
            c[0] / (th * th) + c[1] * hf * hf + c[2] * hf / th + c[3] / th + c[4] * hf + c[5]
        };
        Self {
            l: x(&SAINSOT[0]),
            m: x(&SAINSOT[1]),
            p: x(&SAINSOT[2]),
            q: x(&SAINSOT[3]),
            base_radius_m: w.base_radius_m,
            root_radius_m: w.root_radius_m,
            s_f: 2.0 * w.root_radius_m * th,
        }
    }

    /// Compliance per unit width times E at load angle `alpha1`.
    pub(crate) fn compliance(&self, alpha1: f64) -> f64 {
        let c = alpha1.cos();
        let u = (self.base_radius_m / c - self.root_radius_m) / self.s_f;
        let t = alpha1.tan();
        c * c * (self.l * u * u + self.m * u + self.p * (1.0 + self.q * t * t))
    }
}

/// The pair's two teeth, fillets and Hertz contact: everything to evaluate one pair's stiffness.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshModel {
    /// The pair geometry.
    pub geometry: PairGeometry,
    /// Healthy pinion tooth.
    pub pinion: ToothBeam,
    /// Gear tooth.
    pub gear: ToothBeam,
    /// Pinion fillet foundation.
    pub pinion_fillet: Fillet,
    /// Gear fillet foundation.
    pub gear_fillet: Fillet,
}

impl MeshModel {
    /// Builds the model of a validated pair.
    pub fn new(geometry: &PairGeometry) -> Self {
        Self {
            geometry: *geometry,
            pinion: ToothBeam::healthy(&geometry.pinion),
            gear: ToothBeam::healthy(&geometry.gear),
            pinion_fillet: Fillet::new(&geometry.pinion),
            gear_fillet: Fillet::new(&geometry.gear),
        }
    }

    /// Compliance (per unit width times E) of everything except the pinion tooth beam, for
    /// contact at `d_m` from the start of engagement, given the gear tooth moments there.
    pub(crate) fn rest_compliance(&self, d_m: f64, gear_moments: &SectionMoments) -> f64 {
        let g = &self.geometry;
        let (a_p, a_g) = (g.pinion_load_angle(d_m), g.gear_load_angle(d_m));
        hertz_compliance(g.poisson_ratio)
            + self.pinion_fillet.compliance(a_p)
            + self.gear_fillet.compliance(a_g)
            + tooth_compliance(gear_moments, a_g, g.poisson_ratio)
    }

    /// Stiffness \[N/m\] of one tooth pair over the width `width_m` with contact at `d_m` from the
    /// start of engagement, the pinion tooth being `pinion` (healthy or cracked), each integral
    /// evaluated with `rule` in cells of at most `max_cell` rad.
    pub fn pair_stiffness(
        &self,
        d_m: f64,
        pinion: &ToothBeam,
        width_m: f64,
        rule: &GaussLegendre,
        max_cell: f64,
    ) -> f64 {
        let g = &self.geometry;
        let a_p = g.pinion_load_angle(d_m);
        let gear_m = self
            .gear
            .moments_from(-g.gear_load_angle(d_m), rule, max_cell);
        let pin_m = pinion.moments_from(-a_p, rule, max_cell);
        let c = self.rest_compliance(d_m, &gear_m) + tooth_compliance(&pin_m, a_p, g.poisson_ratio);
        g.youngs_modulus_pa * width_m / c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gear::geometry::GearPairParams;

    #[test]
    fn uniform_beam_bending_matches_cantilever_formula() {
        // A straight segment alone with the load on its top end (alpha1 = 0 at eta = eta_b, c = 1):
        // 3/2 int (1 - eta)^2 / S^3 d eta is the cantilever compliance L^3 / (3 E I) in these units
        // (Timoshenko): with l = 1 - eta_root when eta_b = 1, 3/2 l^3/3 / S^3.
        let beam = ToothBeam {
            alpha2: 0.1,
            alpha_root: 0.1,
            alpha_tip: 0.0,
            straight: Some((0.6, 1.0)),
            crack: None,
        };
        let m = beam.root_moments();
        let s: f64 = 0.1f64.sin();
        let bending = 1.5 * (m.b0 - 2.0 * m.b1 + m.b2);
        let l: f64 = 0.4;
        let expected = 1.5 * l.powi(3) / 3.0 / s.powi(3);
        assert!((bending - expected).abs() < 1e-12 * expected);
    }

    #[test]
    fn cumulative_moments_equal_direct_integration() {
        // The table accumulates cell integrals; a single high-order rule over the whole span is an
        // independent evaluation of the same integrals.
        let g = PairGeometry::new(&GearPairParams::default()).unwrap();
        let model = MeshModel::new(&g);
        let lows: Vec<f64> = (0..50)
            .map(|j| -g.pinion_load_angle(j as f64 * g.path_length_m / 50.0))
            .collect();
        let fine = GaussLegendre::new(40);
        for beam in [model.pinion, model.pinion.with_crack(0.04)] {
            let along = beam.moments_along(&lows, &GaussLegendre::new(4), 1e-3);
            for (j, &lo) in lows.iter().enumerate() {
                let direct = beam.moments_from(lo, &fine, 0.05);
                for (x, y) in [(along[j].b0, direct.b0), (along[j].a, direct.a)] {
                    assert!((x - y).abs() < 1e-11 * y.abs(), "{x} vs {y}");
                }
            }
        }
    }
}
