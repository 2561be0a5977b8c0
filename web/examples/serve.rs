//! Builds the tuning page and serves it on loopback: the binding compiled to WebAssembly
//! (`cargo build --release --target wasm32-unknown-unknown -p stiction-web`), its JavaScript glue
//! made by `wasm-bindgen` (the CLI of the version the binding pins), and the static page.
//!
//! `cargo run --release -p stiction-web --example serve` prints the address to open.

use std::path::{Component, Path, PathBuf};
use std::process::{Command, ExitCode};

use clap::Parser;

/// The wasm-bindgen version the binding pins (`web/Cargo.toml`); its CLI must be the same.
const WASM_BINDGEN: &str = "0.2.130";

/// Builds the tuning page and serves it on 127.0.0.1.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// The port on 127.0.0.1 (0: any free port; the address is printed).
    #[arg(long, default_value_t = 8000)]
    port: u16,
    /// Serve what was built before, without building the WebAssembly module again.
    #[arg(long)]
    no_build: bool,
}

fn main() -> ExitCode {
    let args = match Args::try_parse() {
        Ok(args) => args,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version
        // One line, as the other examples answer: clap's first, without its hint.
        Err(e) => {
            let text = e.to_string();
            eprintln!("{}", text.lines().next().unwrap_or_default());
            return ExitCode::from(2);
        }
    };
    match serve(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn serve(args: &Args) -> Result<(), String> {
    let target = target_folder()?;
    let pkg = target.join("web-pkg");
    if !args.no_build {
        build(&target, &pkg)?;
    }
    let server = tiny_http::Server::http(("127.0.0.1", args.port))
        .map_err(|e| format!("--port: cannot listen on 127.0.0.1:{}: {e}", args.port))?;
    let address = server.server_addr().to_ip().ok_or("the server has no IP address")?;
    println!("serving the tuning page at http://{address}/");
    let page = Path::new(env!("CARGO_MANIFEST_DIR")).join("static");
    for request in server.incoming_requests() {
        let file = resolve(request.url(), &page, &pkg);
        let response = match file.and_then(|f| std::fs::read(&f).ok().map(|body| (f, body))) {
            Some((file, body)) => {
                tiny_http::Response::from_data(body).with_header(content_type(&file))
            }
            None => tiny_http::Response::from_string("not found").with_status_code(404),
        };
        // A browser that went away mid-response is no reason to stop serving.
        let _ = request.respond(response);
    }
    Ok(())
}

/// `<target>`, from this example's own path `<target>/<profile>/examples/serve`.
fn target_folder() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("this program's path: {e}"))?;
    exe.ancestors().nth(3).map(Path::to_path_buf).ok_or_else(|| "no target folder".into())
}

/// The binding built for the browser in release (the page's speed is the release build's) and
/// its glue written to `pkg` by wasm-bindgen.
fn build(target: &Path, pkg: &Path) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--target", "wasm32-unknown-unknown", "-p", "stiction-web"])
        .arg("--target-dir")
        .arg(target)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .status()
        .map_err(|e| format!("cargo: {e}"))?;
    if !status.success() {
        return Err("building the WebAssembly module failed (is the target installed? \
                    `rustup target add wasm32-unknown-unknown`)"
            .into());
    }
    let install = format!("`cargo install wasm-bindgen-cli --version ={WASM_BINDGEN}`");
    let version = Command::new("wasm-bindgen")
        .arg("--version")
        .output()
        .map_err(|e| format!("wasm-bindgen: {e}; install it with {install}"))?;
    let version = String::from_utf8_lossy(&version.stdout);
    if version.split_whitespace().nth(1) != Some(WASM_BINDGEN) {
        return Err(format!("{} is not the binding's {WASM_BINDGEN}: {install}", version.trim()));
    }
    let wasm = target.join("wasm32-unknown-unknown/release/stiction_web.wasm");
    let status = Command::new("wasm-bindgen")
        .args(["--target", "web", "--no-typescript", "--out-dir"])
        .arg(pkg)
        .arg(&wasm)
        .status()
        .map_err(|e| format!("wasm-bindgen: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("wasm-bindgen failed on {}", wasm.display()))
    }
}

/// The file of `url`: `/pkg/...` from the generated glue, anything else from the page's folder
/// (`/` is its `index.html`); `None` for a path that leaves them.
fn resolve(url: &str, page: &Path, pkg: &Path) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or_default().trim_start_matches('/');
    let relative = Path::new(if path.is_empty() { "index.html" } else { path });
    if !relative.components().all(|c| matches!(c, Component::Normal(_))) {
        return None;
    }
    match relative.strip_prefix("pkg") {
        Ok(rest) => Some(pkg.join(rest)),
        Err(_) => Some(page.join(relative)),
    }
}

/// The `Content-Type` of `file`: a module worker and `WebAssembly.instantiateStreaming` need the
/// right ones.
fn content_type(file: &Path) -> tiny_http::Header {
    let kind = match file.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("toml") => "application/toml; charset=utf-8",
        Some("png") => "image/png",
        _ => "application/octet-stream",
    };
    tiny_http::Header::from_bytes("Content-Type", kind).expect("a valid header")
}
