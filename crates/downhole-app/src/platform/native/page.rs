//! The address of the parameters in the desktop app: a link to the web app served locally
//! (`scripts/serve.sh`); there is no page address to keep in step.

/// A link that restores the parameters of query `q`.
pub fn share_url(q: &str) -> String {
    format!("http://127.0.0.1:8080/?{q}")
}

/// Keep the page address in step with the parameters (web only: nothing here).
pub fn replace_url_query(_q: &str) {}
