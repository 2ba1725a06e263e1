//! A file dropped on a window the way a file manager drops it: the source
//! side of the X drag-and-drop protocol (XDND, version 5), offering one
//! `text/uri-list`, so that the window's own drop handling (winit's) runs
//! as it would for a person.

use std::time::{Duration, Instant};
use x11rb::connection::Connection;
use x11rb::protocol::Event;
use x11rb::protocol::xproto::{
    ClientMessageEvent, ConnectionExt, CreateWindowAux, EventMask, PropMode, SELECTION_NOTIFY_EVENT,
    SelectionNotifyEvent, WindowClass,
};
use x11rb::wrapper::ConnectionExt as _;

/// Drops `path` on window `target` of `display` at window pixel (`x`, `y`)
/// (the window stands at the origin of a display without a window manager).
pub fn drop_file(display: &str, target: u32, (x, y): (i16, i16), path: &std::path::Path) -> Result<(), String> {
    let (conn, screen) = x11rb::connect(Some(display)).map_err(|e| format!("cannot connect to {display}: {e}"))?;
    let e = |e: &dyn std::fmt::Display| format!("XDND: {e}");
    let root = conn.setup().roots[screen].root;
    let source = conn.generate_id().map_err(|x| e(&x))?;
    conn.create_window(0, source, root, 0, 0, 1, 1, 0, WindowClass::INPUT_OUTPUT, 0, &CreateWindowAux::new())
        .map_err(|x| e(&x))?;
    let atom = |name: &str| -> Result<u32, String> {
        Ok(conn.intern_atom(false, name.as_bytes()).map_err(|x| e(&x))?.reply().map_err(|x| e(&x))?.atom)
    };
    let [selection, enter, position, status, drop, finished, copy, uri_list] = [
        "XdndSelection",
        "XdndEnter",
        "XdndPosition",
        "XdndStatus",
        "XdndDrop",
        "XdndFinished",
        "XdndActionCopy",
        "text/uri-list",
    ]
    .map(atom);
    let (selection, uri_list) = (selection?, uri_list?);
    conn.set_selection_owner(source, selection, x11rb::CURRENT_TIME).map_err(|x| e(&x))?;
    let send = |kind: u32, data: [u32; 5]| -> Result<(), String> {
        let message = ClientMessageEvent::new(32, target, kind, data);
        conn.send_event(false, target, EventMask::NO_EVENT, message).map_err(|x| e(&x))?;
        conn.flush().map_err(|x| e(&x))
    };
    send(enter?, [source, 5 << 24, uri_list, 0, 0])?;
    let at = ((x as u32) << 16) | (y as u32 & 0xffff);
    send(position?, [source, 0, at, x11rb::CURRENT_TIME, copy?])?;
    let uri = format!("file://{}\r\n", path.display());
    let (status, drop, finished) = (status?, drop?, finished?);
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(30) {
        let Some(event) = conn.poll_for_event().map_err(|x| e(&x))? else {
            std::thread::sleep(Duration::from_millis(20));
            continue;
        };
        match event {
            Event::ClientMessage(m) if m.type_ == status => {
                if m.data.as_data32()[1] & 1 == 0 {
                    return Err("the window refused the drop (XdndStatus without accept)".into());
                }
                send(drop, [source, 0, x11rb::CURRENT_TIME, 0, 0])?;
            }
            Event::SelectionRequest(r) => {
                conn.change_property8(PropMode::REPLACE, r.requestor, r.property, uri_list, uri.as_bytes())
                    .map_err(|x| e(&x))?;
                let notify = SelectionNotifyEvent {
                    response_type: SELECTION_NOTIFY_EVENT,
                    sequence: 0,
                    time: r.time,
                    requestor: r.requestor,
                    selection: r.selection,
                    target: r.target,
                    property: r.property,
                };
                conn.send_event(false, r.requestor, EventMask::NO_EVENT, notify).map_err(|x| e(&x))?;
                conn.flush().map_err(|x| e(&x))?;
            }
            Event::ClientMessage(m) if m.type_ == finished => return Ok(()),
            _ => {}
        }
    }
    Err("the window did not finish the drop within 30 s".into())
}
