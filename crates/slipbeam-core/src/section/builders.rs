//! Fibre layouts of common sections. Reference axis: the gross section's mid-depth (its
//! centroid for the symmetric shapes here); y upward.
//!
//! * Rectangle b × d in n equal layers, plus reinforcement layers (area, depth below the top
//!   face). The concrete displaced by the bars is not subtracted (≈ 1 % of the slab).
//! * I-section (h, b, t_w, t_f, r): each flange in `flange_layers`, the web between the flanges
//!   in `web_layers`, and the four root fillets (area (1 − π/4) r² each) as two lumped fibres of
//!   area 2(1 − π/4) r² at y = ±(h/2 − t_f − e), e = (10 − 3π)/(12 − 3π) r = 0.2234 r, their
//!   centroid (theory.md §3.1). This reproduces catalogue A and I to 0.1 %.

use super::fiber::Fiber;

/// Fibres of a solid rectangle (law index `law`).
pub fn rectangle(width: f64, depth: f64, layers: usize, law: usize) -> Vec<Fiber> {
    let t = depth / layers as f64;
    (0..layers)
        .map(|i| Fiber {
            y: -depth / 2.0 + t * (i as f64 + 0.5),
            area: width * t,
            law,
        })
        .collect()
}

/// Dimensions of an I-section [mm].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IDims {
    /// Depth.
    pub h: f64,
    /// Flange width.
    pub b: f64,
    /// Web thickness.
    pub tw: f64,
    /// Flange thickness.
    pub tf: f64,
    /// Root radius.
    pub r: f64,
}

/// Fibres of a doubly symmetric I-section with root fillets (law index `law`).
pub fn i_section(d: IDims, flange_layers: usize, web_layers: usize, law: usize) -> Vec<Fiber> {
    let IDims { h, b, tw, tf, r } = d;
    let mut fibers = Vec::with_capacity(2 * flange_layers + web_layers + 2);
    let tl = tf / flange_layers as f64;
    for i in 0..flange_layers {
        let y = h / 2.0 - tl * (i as f64 + 0.5);
        fibers.push(Fiber { y, area: b * tl, law });
        fibers.push(Fiber {
            y: -y,
            area: b * tl,
            law,
        });
    }
    let hw = h - 2.0 * tf;
    let tl = hw / web_layers as f64;
    for i in 0..web_layers {
        fibers.push(Fiber {
            y: -hw / 2.0 + tl * (i as f64 + 0.5),
            area: tw * tl,
            law,
        });
    }
    if r > 0.0 {
        let pi = std::f64::consts::PI;
        let e = (10.0 - 3.0 * pi) / (12.0 - 3.0 * pi) * r;
        let a = 2.0 * (1.0 - pi / 4.0) * r * r;
        fibers.push(Fiber {
            y: h / 2.0 - tf - e,
            area: a,
            law,
        });
        fibers.push(Fiber {
            y: -(h / 2.0 - tf - e),
            area: a,
            law,
        });
    }
    fibers
}

/// Dimensions and tabulated properties of a rolled section.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RolledSection {
    /// Depth h [mm].
    pub h: f64,
    /// Flange width b [mm].
    pub b: f64,
    /// Web thickness [mm].
    pub tw: f64,
    /// Flange thickness [mm].
    pub tf: f64,
    /// Root radius [mm].
    pub r: f64,
    /// Tabulated area [mm²].
    pub area: f64,
    /// Tabulated second moment of area (strong axis) [mm⁴].
    pub iy: f64,
    /// Tabulated plastic modulus (strong axis) [mm³].
    pub wply: f64,
}

impl RolledSection {
    /// The dimensions.
    pub fn dims(&self) -> IDims {
        IDims {
            h: self.h,
            b: self.b,
            tw: self.tw,
            tf: self.tf,
            r: self.r,
        }
    }
}

const CATALOGUE: &str = include_str!("catalogue.csv");

/// Looks up a European rolled section by name (`IPE400`, `HEB 300`; case and spaces ignored).
pub fn catalogue(name: &str) -> Option<RolledSection> {
    let key: String = name
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_uppercase();
    CATALOGUE
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("name"))
        .find_map(|l| {
            let mut cols = l.split(',');
            if cols.next()?.trim() != key {
                return None;
            }
            let v: Vec<f64> = cols.filter_map(|c| c.trim().parse().ok()).collect();
            (v.len() == 8).then(|| RolledSection {
                h: v[0],
                b: v[1],
                tw: v[2],
                tf: v[3],
                r: v[4],
                area: v[5],
                iy: v[6],
                wply: v[7],
            })
        })
}

/// All names in the catalogue.
pub fn catalogue_names() -> Vec<&'static str> {
    CATALOGUE
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("name"))
        .filter_map(|l| l.split(',').next())
        .collect()
}
