// A drag-and-drop source for the window tests: drops files on a window through the XDND
// protocol (freedesktop.org's "Drag-and-Drop Protocol for the X Window System", version 5),
// the way a file manager does. xdotool cannot drag from outside the window under Xvfb, and
// GLFW reads drops only through XDND, so this is what lets a test drop a file for real.
//
//   xdnd_drop WINDOW X Y PATH...    (WINDOW: the target's X window id; X Y: a point in it)
//
// It sends XdndEnter and XdndPosition, waits for the target's XdndStatus to accept, sends
// XdndDrop, answers the target's request for the XdndSelection with a text/uri-list of the
// paths, and exits 0 once the target says XdndFinished. Exit 1: refused, or nothing heard in
// 10 seconds; 2: usage.
#include <X11/Xatom.h>
#include <X11/Xlib.h>

#include <time.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct Atoms {
    Atom aware, enter, position, status, drop, finished, selection, actionCopy, uriList;
    explicit Atoms(Display* d)
        : aware(XInternAtom(d, "XdndAware", False)), enter(XInternAtom(d, "XdndEnter", False)),
          position(XInternAtom(d, "XdndPosition", False)), status(XInternAtom(d, "XdndStatus", False)),
          drop(XInternAtom(d, "XdndDrop", False)), finished(XInternAtom(d, "XdndFinished", False)),
          selection(XInternAtom(d, "XdndSelection", False)), actionCopy(XInternAtom(d, "XdndActionCopy", False)),
          uriList(XInternAtom(d, "text/uri-list", False)) {}
};

// A file:// URI for a path, with the characters a URI cannot hold percent-encoded.
std::string fileUri(const std::string& path) {
    std::string uri = "file://";
    for (unsigned char c : path) {
        if (std::isalnum(c) || std::string("/-._~").find(char(c)) != std::string::npos) uri += char(c);
        else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            uri += hex;
        }
    }
    return uri;
}

void sendClientMessage(Display* d, Window target, Atom type, long l0, long l1, long l2, long l3, long l4) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.display = d;
    e.xclient.window = target;
    e.xclient.message_type = type;
    e.xclient.format = 32;
    e.xclient.data.l[0] = l0;
    e.xclient.data.l[1] = l1;
    e.xclient.data.l[2] = l2;
    e.xclient.data.l[3] = l3;
    e.xclient.data.l[4] = l4;
    XSendEvent(d, target, False, NoEventMask, &e);
    XFlush(d);
}

// The next event for us, or false after the deadline.
bool nextEvent(Display* d, XEvent& e, std::chrono::steady_clock::time_point deadline) {
    while (std::chrono::steady_clock::now() < deadline) {
        if (XPending(d)) {
            XNextEvent(d, &e);
            return true;
        }
        struct timespec nap = {0, 10'000'000};
        nanosleep(&nap, nullptr);
    }
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: xdnd_drop WINDOW X Y PATH...\n");
        return 2;
    }
    Display* d = XOpenDisplay(nullptr);
    if (!d) {
        std::fprintf(stderr, "xdnd_drop: cannot open the display\n");
        return 1;
    }
    const Window target = Window(std::strtoul(argv[1], nullptr, 0));
    const int x = std::atoi(argv[2]), y = std::atoi(argv[3]);
    std::string uris;
    for (int i = 4; i < argc; ++i) uris += fileUri(argv[i]) + "\r\n";
    const Atoms a(d);

    // The source: an unmapped window that owns the XdndSelection while the drop lasts.
    const Window source = XCreateSimpleWindow(d, DefaultRootWindow(d), 0, 0, 1, 1, 0, 0, 0);
    XSetSelectionOwner(d, a.selection, source, CurrentTime);

    // The point in root coordinates, as XdndPosition gives it.
    int rootX = 0, rootY = 0;
    Window child = 0;
    XTranslateCoordinates(d, target, DefaultRootWindow(d), x, y, &rootX, &rootY, &child);

    const long version = 5;
    sendClientMessage(d, target, a.enter, long(source), version << 24, long(a.uriList), 0, 0);
    sendClientMessage(d, target, a.position, long(source), 0, (long(rootX) << 16) | long(rootY), CurrentTime,
                      long(a.actionCopy));

    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    bool dropped = false;
    XEvent e;
    while (nextEvent(d, e, deadline)) {
        if (e.type == ClientMessage && Atom(e.xclient.message_type) == a.status && !dropped) {
            if (!(e.xclient.data.l[1] & 1)) {
                std::fprintf(stderr, "xdnd_drop: the window does not accept text/uri-list\n");
                return 1;
            }
            sendClientMessage(d, target, a.drop, long(source), 0, CurrentTime, 0, 0);
            dropped = true;
        } else if (e.type == SelectionRequest) {
            // The target asks for the data: the URIs on its property, then a SelectionNotify.
            const XSelectionRequestEvent& r = e.xselectionrequest;
            XEvent reply{};
            reply.xselection.type = SelectionNotify;
            reply.xselection.display = d;
            reply.xselection.requestor = r.requestor;
            reply.xselection.selection = r.selection;
            reply.xselection.target = r.target;
            reply.xselection.time = r.time;
            reply.xselection.property = None;
            if (r.target == a.uriList && r.property != None) {
                XChangeProperty(d, r.requestor, r.property, a.uriList, 8, PropModeReplace,
                                reinterpret_cast<const unsigned char*>(uris.data()), int(uris.size()));
                reply.xselection.property = r.property;
            }
            XSendEvent(d, r.requestor, False, NoEventMask, &reply);
            XFlush(d);
        } else if (e.type == ClientMessage && Atom(e.xclient.message_type) == a.finished) {
            XCloseDisplay(d);
            return 0;
        }
    }
    std::fprintf(stderr, "xdnd_drop: %s\n", dropped ? "the window never said XdndFinished" : "the window never answered XdndPosition");
    return 1;
}
