// Small DOM writes that do nothing when nothing changes: an unchanged page costs WebKit no style,
// layout or paint work, which matters while a point is dragged (a pointer event every 8 ms).

/** Sets the text of `el` when it differs. */
export function setText(el: Node, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets attribute `name` of `el` when it differs. */
export function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

/** Enables or disables a control when that changes. */
export function setDisabled(el: HTMLButtonElement | HTMLInputElement, disabled: boolean): void {
  if (el.disabled !== disabled) el.disabled = disabled;
}
