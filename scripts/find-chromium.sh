#!/usr/bin/env bash
# Prints the headless Chromium the web build's tests drive: $CHROMIUM when set, else Debian's
# chromium, else a Chromium or Chrome already installed (Ubuntu ships Chromium only as a snap;
# hosted CI machines come with Chrome). Exits with 1 when there is none.
for b in "${CHROMIUM:-}" /usr/bin/chromium /usr/bin/chromium-browser /snap/bin/chromium \
  /usr/bin/google-chrome /usr/bin/google-chrome-stable; do
  if [ -n "$b" ] && [ -x "$b" ]; then
    printf '%s\n' "$b"
    exit 0
  fi
done
exit 1
