// Getting files into the page: the file pickers and drag-and-drop anywhere on the page.
// Nothing is uploaded: File objects are read here, in the browser.

export function onFilesPicked(input: HTMLInputElement, handle: (files: File[]) => void): void {
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    input.value = ''; // picking the same file again must fire again
    if (files.length) handle(files);
  });
}

/** Drop anywhere: shows the overlay while files are dragged over the window. */
export function enableDrop(overlay: HTMLElement, handle: (files: File[]) => void): void {
  let depth = 0;
  const hasFiles = (e: DragEvent) => [...(e.dataTransfer?.types ?? [])].includes('Files');
  window.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    depth++;
    overlay.hidden = false;
  });
  window.addEventListener('dragleave', (e) => {
    if (!hasFiles(e)) return;
    depth = Math.max(0, depth - 1);
    if (depth === 0) overlay.hidden = true;
  });
  window.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
  });
  window.addEventListener('drop', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth = 0;
    overlay.hidden = true;
    const files = [...(e.dataTransfer?.files ?? [])];
    if (files.length) handle(files);
  });
}

async function read<T>(file: File, how: (file: File) => Promise<T>): Promise<T> {
  try {
    return await how(file);
  } catch (e) {
    throw new Error(`${file.name}: could not be read (${e instanceof Error ? e.message : String(e)})`);
  }
}

/** A labels file as text. */
export function readText(file: File): Promise<string> {
  return read(file, (f) => f.text());
}

/** A motion file's bytes as they are (the loaders take any encoding; Latin-1 comments stay). */
export function readBytes(file: File): Promise<Uint8Array> {
  return read(file, async (f) => new Uint8Array(await f.arrayBuffer()));
}
