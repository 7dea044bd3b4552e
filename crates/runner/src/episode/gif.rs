//! An episode as an animated GIF: one panel per team, side by side, each
//! with the λ heat map, obstacles, every agent with its 3×3 footprint and a
//! fading trail, the intruders and the catches, and a header with the step
//! and the running reward; one colour bar for all panels.
//!
//! Frames are drawn in RGB with plotters (its bundled font for the text),
//! mapped onto one fixed palette (the heat scale in [`LEVELS`] steps, the
//! agents' colours and their fades, greys for the text), and each frame
//! after the first stores only the rectangle that changed, the rest
//! transparent: the λ map changes a band at a time, so this keeps an
//! episode of 50 × 50 cells well under a megabyte.

use std::borrow::Cow;
use std::collections::HashMap;

use anyhow::{Result, anyhow, bail};
use plotters::prelude::*;

use super::{Film, OBSTACLE, Replay, agent_colour, heat};

/// Heat levels a GIF frame shows λ in (the page shows 256).
pub const LEVELS: usize = 10;
/// Steps of trail behind each agent.
const TRAIL: usize = 24;
/// Frames a catch stays marked.
const CATCH_FRAMES: usize = 3;
const HEADER: u32 = 40;
const MARGIN: u32 = 8;
const GAP: u32 = 16;
const BAR: u32 = 14;
const BAR_LABELS: u32 = 64;
const TRANSPARENT: u8 = 255;
const WHITE_RGB: [u8; 3] = [255, 255, 255];
const BLACK_RGB: [u8; 3] = [0, 0, 0];
/// Intruders and catches: a colour that is neither heat nor agent.
const INTRUDER: [u8; 3] = [0, 0, 0];
const CATCH: [u8; 3] = [230, 0, 230];

/// How the animation is cut.
#[derive(Debug, Clone, Copy)]
pub struct GifOptions {
    /// One frame every `every` steps (the last step always has one).
    pub every: usize,
    /// Hundredths of a second per frame.
    pub delay: u16,
}

impl GifOptions {
    /// About 100 frames for any horizon, 12.5 a second: an episode in
    /// about eight seconds, and under a megabyte for two teams on 50 × 50.
    pub fn for_horizon(horizon: u32) -> GifOptions {
        GifOptions { every: (horizon as usize).div_ceil(100).max(1), delay: 8 }
    }
}

/// Pixels per cell: about 250 pixels for the longer side, 2 to 8 per cell.
pub fn cell_pixels(height: usize, width: usize) -> u32 {
    (250 / height.max(width).max(1)).clamp(2, 8) as u32
}

/// The GIF of `films` (one panel each, same map and seed) as bytes.
pub fn encode(films: &[Film], options: GifOptions) -> Result<Vec<u8>> {
    let Some(first) = films.first() else { bail!("no episode to animate") };
    if films
        .iter()
        .any(|f| f.height != first.height || f.width != first.width || f.shots.len() != first.shots.len())
    {
        bail!("the teams side by side must play the same map for the same number of steps");
    }
    let scale = cell_pixels(first.height, first.width);
    let panel_w = first.width as u32 * scale;
    let map_h = first.height as u32 * scale;
    let width = MARGIN + films.len() as u32 * (panel_w + GAP) + BAR + BAR_LABELS;
    let height = HEADER + map_h + MARGIN;
    let (w16, h16) = (u16::try_from(width), u16::try_from(height));
    let (Ok(w16), Ok(h16)) = (w16, h16) else {
        bail!("a {width} × {height} picture is too large for a GIF")
    };
    let mut palette = Palette::new(films.iter().map(Film::n_agents).max().unwrap_or(0));

    let steps = first.shots.len();
    let mut frame_steps: Vec<usize> = (0..steps).step_by(options.every.max(1)).collect();
    if frame_steps.last() != Some(&(steps - 1)) {
        frame_steps.push(steps - 1);
    }

    let mut out = Vec::new();
    {
        let mut encoder = ::gif::Encoder::new(&mut out, w16, h16, &palette.bytes()).map_err(gif_err)?;
        encoder.set_repeat(::gif::Repeat::Infinite).map_err(gif_err)?;
        let mut replays: Vec<Replay<'_>> = films.iter().map(Replay::new).collect();
        let mut advanced = 0;
        let mut previous: Option<Vec<u8>> = None;
        let mut rgb = vec![0u8; width as usize * height as usize * 3];
        for (k, &step) in frame_steps.iter().enumerate() {
            for shot_index in advanced..=step {
                for (replay, film) in replays.iter_mut().zip(films) {
                    replay.advance(&film.shots[shot_index]);
                }
            }
            advanced = step + 1;
            // Each catch stays marked for CATCH_FRAMES frames.
            let from = if k >= CATCH_FRAMES { frame_steps[k - CATCH_FRAMES] + 1 } else { 0 };
            draw_frame(&mut rgb, (width, height), scale, films, &replays, step, from)?;
            let indexed = palette.index(&rgb);
            let last = k + 1 == frame_steps.len();
            let delay = if last { 300 } else { options.delay };
            let frame = match &previous {
                None => full_frame(&indexed, w16, h16, delay),
                Some(before) => changed_frame(before, &indexed, width as usize, delay),
            };
            encoder.write_frame(&frame).map_err(gif_err)?;
            previous = Some(indexed);
        }
        encoder.into_inner().map_err(gif_err)?;
    }
    Ok(out)
}

fn gif_err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("encoding the GIF: {e}")
}

fn full_frame(indexed: &[u8], width: u16, height: u16, delay: u16) -> ::gif::Frame<'static> {
    ::gif::Frame {
        width,
        height,
        delay,
        dispose: ::gif::DisposalMethod::Keep,
        buffer: Cow::Owned(indexed.to_vec()),
        ..::gif::Frame::default()
    }
}

/// The smallest rectangle holding every pixel that differs from `before`,
/// unchanged pixels in it transparent.
fn changed_frame(before: &[u8], now: &[u8], width: usize, delay: u16) -> ::gif::Frame<'static> {
    let height = now.len() / width;
    let (mut top, mut bottom, mut left, mut right) = (height, 0, width, 0);
    for y in 0..height {
        let row = y * width..(y + 1) * width;
        let (a, b) = (&before[row.clone()], &now[row]);
        if a == b {
            continue;
        }
        let first = a.iter().zip(b).position(|(x, y)| x != y).unwrap_or(0);
        let last = a.iter().zip(b).rposition(|(x, y)| x != y).unwrap_or(0);
        (top, bottom) = (top.min(y), bottom.max(y));
        (left, right) = (left.min(first), right.max(last));
    }
    if top > bottom {
        // Nothing changed: one transparent pixel keeps the frame's delay.
        (top, bottom, left, right) = (0, 0, 0, 0);
    }
    let (w, h) = (right - left + 1, bottom - top + 1);
    let mut buffer = Vec::with_capacity(w * h);
    for y in top..=bottom {
        for x in left..=right {
            let i = y * width + x;
            buffer.push(if before[i] == now[i] { TRANSPARENT } else { now[i] });
        }
    }
    ::gif::Frame {
        left: left as u16,
        top: top as u16,
        width: w as u16,
        height: h as u16,
        delay,
        dispose: ::gif::DisposalMethod::Keep,
        transparent: Some(TRANSPARENT),
        buffer: Cow::Owned(buffer),
        ..::gif::Frame::default()
    }
}

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// `colour` taken `fade` of the way to white.
fn faded(colour: [u8; 3], fade: f64) -> [u8; 3] {
    colour.map(|c| (f64::from(c) + (255.0 - f64::from(c)) * fade).round() as u8)
}

/// The trail's fades, newest segment first.
const FADES: [f64; 4] = [0.0, 0.35, 0.6, 0.8];

/// The heat colour of `v` in 0..=1 on the GIF's scale of [`LEVELS`] steps.
fn heat_level(v: f64) -> [u8; 3] {
    let level = (v.clamp(0.0, 1.0) * (LEVELS - 1) as f64).round();
    heat(level / (LEVELS - 1) as f64)
}

#[allow(clippy::too_many_arguments)]
fn draw_frame(
    rgb_buffer: &mut [u8],
    size: (u32, u32),
    scale: u32,
    films: &[Film],
    replays: &[Replay<'_>],
    step: usize,
    catches_from: usize,
) -> Result<()> {
    crate::plots::register_font();
    let plot_err = |e: plotters::drawing::DrawingAreaErrorKind<_>| anyhow!("drawing a GIF frame: {e}");
    let root = BitMapBackend::with_buffer(rgb_buffer, size).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let s = scale as i32;
    for (p, (film, replay)) in films.iter().zip(replays).enumerate() {
        let x0 = (MARGIN + p as u32 * (film.width as u32 * scale + GAP)) as i32;
        let y0 = HEADER as i32;
        let shot = &film.shots[step];
        let header = format!("{}   step {} / {}", film.label, shot.t, film.horizon);
        let caught: usize = film.shots[1..=step].iter().map(|s| s.catches.len()).sum();
        let line2 = format!("reward {:.1}   coverage {:.3}   caught {caught}", shot.total, shot.coverage);
        root.draw(&Text::new(header, (x0, 4), ("sans-serif", 15).into_font().color(&BLACK)))
            .map_err(plot_err)?;
        root.draw(&Text::new(line2, (x0, 21), ("sans-serif", 13).into_font().color(&BLACK)))
            .map_err(plot_err)?;

        let lambda = replay.lambda();
        let cell_rect = |cell: usize| {
            let (r, c) = ((cell / film.width) as i32, (cell % film.width) as i32);
            [(x0 + c * s, y0 + r * s), (x0 + c * s + s, y0 + r * s + s)]
        };
        let centre = |cell: u32| {
            let (r, c) = ((cell as usize / film.width) as i32, (cell as usize % film.width) as i32);
            (x0 + c * s + s / 2, y0 + r * s + s / 2)
        };
        for (cell, &l) in lambda.iter().enumerate() {
            let colour = if film.obstacles[cell] { OBSTACLE } else { heat_level(l / film.lambda_max) };
            root.draw(&Rectangle::new(cell_rect(cell), rgb(colour).filled())).map_err(plot_err)?;
        }
        // Trails: the last TRAIL steps, older segments paler.
        for agent in 0..film.n_agents() {
            let start = step.saturating_sub(TRAIL);
            let points: Vec<(i32, i32)> =
                film.shots[start..=step].iter().map(|s| centre(s.agents[agent])).collect();
            let segment = TRAIL / FADES.len();
            for (i, pair) in points.windows(2).enumerate() {
                let age = points.len() - 2 - i;
                let colour = faded(agent_colour(agent), FADES[(age / segment).min(FADES.len() - 1)]);
                root.draw(&PathElement::new(pair.to_vec(), rgb(colour).stroke_width(2))).map_err(plot_err)?;
            }
        }
        for &cell in &shot.intruders {
            root.draw(&Circle::new(centre(cell), (s / 3).max(1), rgb(INTRUDER).filled()))
                .map_err(plot_err)?;
        }
        for shot in &film.shots[catches_from..=step] {
            for &cell in &shot.catches {
                root.draw(&Circle::new(centre(cell), (3 * s / 2).max(3), rgb(CATCH).stroke_width(2)))
                    .map_err(plot_err)?;
            }
        }
        for (agent, &cell) in shot.agents.iter().enumerate() {
            let (cx, cy) = centre(cell);
            let half = s + s / 2;
            let footprint = [(cx - half, cy - half), (cx + half, cy + half)];
            root.draw(&Rectangle::new(footprint, rgb(agent_colour(agent)).stroke_width(1)))
                .map_err(plot_err)?;
            let body = [(cx - s / 2 - 1, cy - s / 2 - 1), (cx + s / 2 + 1, cy + s / 2 + 1)];
            root.draw(&Rectangle::new(body, rgb(agent_colour(agent)).filled())).map_err(plot_err)?;
            root.draw(&Rectangle::new(body, rgb(BLACK_RGB).stroke_width(1))).map_err(plot_err)?;
        }
    }
    // The colour bar, λ from 0 (bottom) to λ_max (top).
    let first = &films[0];
    let bar_x = (size.0 - BAR - BAR_LABELS) as i32;
    let (top, bottom) = (HEADER as i32, (HEADER + first.height as u32 * scale) as i32);
    let span = (bottom - top).max(1);
    for y in top..bottom {
        let v = f64::from(bottom - 1 - y) / f64::from(span - 1).max(1.0);
        root.draw(&Rectangle::new([(bar_x, y), (bar_x + BAR as i32, y + 1)], rgb(heat_level(v)).filled()))
            .map_err(plot_err)?;
    }
    root.draw(&Rectangle::new([(bar_x, top), (bar_x + BAR as i32 - 1, bottom - 1)], BLACK.stroke_width(1)))
        .map_err(plot_err)?;
    let font = ("sans-serif", 12).into_font().color(&BLACK);
    let labels = [
        (top, format!("{:.2} max", first.lambda_max)),
        ((top + bottom) / 2 - 6, format!("{:.2}", first.lambda_max / 2.0)),
        (bottom - 12, "0".to_string()),
    ];
    for (y, label) in labels {
        root.draw(&Text::new(label, (bar_x + BAR as i32 + 4, y), font.clone())).map_err(plot_err)?;
    }
    root.draw(&Text::new("λ", (bar_x + 2, top - 16), font.clone())).map_err(plot_err)?;
    root.present().map_err(plot_err)?;
    Ok(())
}

/// The fixed palette every frame is mapped onto.
struct Palette {
    colours: Vec<[u8; 3]>,
    /// The index of each colour met so far: the palette's own, then the
    /// nearest of every other one drawn (antialiased text edges), kept
    /// across frames so each is searched for once.
    lookup: HashMap<[u8; 3], u8>,
}

impl Palette {
    fn new(n_agents: usize) -> Palette {
        let mut colours = Vec::new();
        colours.extend((0..LEVELS).map(|l| heat(l as f64 / (LEVELS - 1) as f64)));
        colours.extend([WHITE_RGB, BLACK_RGB, OBSTACLE, INTRUDER, CATCH]);
        // Greys, for antialiased text on white.
        colours.extend((1..16).map(|g| [g * 16; 3]));
        for agent in 0..n_agents.min(super::AGENT_COLOURS.len()) {
            colours.extend(FADES.iter().map(|&f| faded(agent_colour(agent), f)));
        }
        colours.dedup();
        let mut lookup = HashMap::new();
        for (i, c) in colours.iter().enumerate() {
            lookup.entry(*c).or_insert(i as u8);
        }
        Palette { colours, lookup }
    }

    /// 256 colours, the last one (transparent) unused by any drawing.
    fn bytes(&self) -> Vec<u8> {
        let mut bytes: Vec<u8> = self.colours.iter().flatten().copied().collect();
        bytes.resize(256 * 3, 255);
        bytes
    }

    /// Each pixel's palette index: exact where the colour is the palette's,
    /// else the nearest (antialiased text edges).
    fn index(&mut self, rgb: &[u8]) -> Vec<u8> {
        let Palette { colours, lookup } = self;
        rgb.chunks_exact(3)
            .map(|p| {
                let key = [p[0], p[1], p[2]];
                *lookup.entry(key).or_insert_with(|| nearest(colours, key))
            })
            .collect()
    }
}

/// The index of the colour of `colours` nearest to `c`.
fn nearest(colours: &[[u8; 3]], c: [u8; 3]) -> u8 {
    let distance = |p: &[u8; 3]| -> i32 { (0..3).map(|k| (i32::from(p[k]) - i32::from(c[k])).pow(2)).sum() };
    colours.iter().enumerate().min_by_key(|(_, p)| distance(p)).map_or(0, |(i, _)| i as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_palette_fits_a_gif_and_leaves_the_transparent_index_free() {
        let mut palette = Palette::new(32);
        assert!(palette.colours.len() < usize::from(TRANSPARENT), "{} colours", palette.colours.len());
        assert_eq!(palette.bytes().len(), 768);
        let indexed = palette.index(&[255, 255, 255, 140, 0, 0, 250, 250, 250]);
        assert_eq!(indexed[0], palette.lookup[&WHITE_RGB]);
        assert_eq!(indexed[1], palette.lookup[&heat(1.0)]);
        assert_eq!(indexed[2], palette.lookup[&WHITE_RGB], "near white is white");
    }

    #[test]
    fn a_changed_frame_holds_only_the_changed_rectangle() {
        let before = vec![0u8; 6 * 4];
        let mut now = before.clone();
        now[6 + 2] = 3;
        now[2 * 6 + 4] = 5;
        let frame = changed_frame(&before, &now, 6, 5);
        assert_eq!((frame.left, frame.top, frame.width, frame.height), (2, 1, 3, 2));
        assert_eq!(&frame.buffer[..], &[3, 255, 255, 255, 255, 5]);
    }
}
