// The map list: the module's built-in maps first, then the MovingAI sample maps the build
// copied to www/maps/ (each with its scenario file where there is one); and the generator's
// map kinds.

const $ = (id) => document.getElementById(id);

export class MapPicker {
  /** `load(source)` loads a map (resolves to whether it did); `tasks` shows a scenario file;
   * `showError(text)` and `play()` as the page does them. */
  constructor({ load, tasks, showError, play }) {
    Object.assign(this, { load, tasks, showError, play });
    /** How many map loads have begun, and how many maps were picked from the list: a picked
     * map, which loads after its file arrives and then fetches its scenario file, goes no
     * further once another map was picked or another load has begun. */
    this.loads = 0;
    this.picks = 0;
  }

  /** A map load has begun (from the list or not). */
  began() { this.loads++; }

  /** Fills the map list and the generator's kinds from what the module and the build have. */
  async fill(call) {
    for (const name of await call('builtinNames')) $('map').append(new Option(name, `builtin:${name}`));
    for (const kind of await call('mapKinds')) $('gen-kind').append(new Option(kind));
    fetch('www/maps/index.json').then((r) => (r.ok ? r.json() : [])).then((names) => {
      for (const n of names) $('map').append(new Option(`MovingAI: ${n}`, `movingai:${n}`));
    }).catch(() => {});
  }

  /** Loads the map chosen in the list. */
  async pick() {
    const [kind, name] = $('map').value.split(/:(.*)/s);
    const pick = ++this.picks;
    if (kind === 'builtin') await this.load({ kind: 'builtin', name });
    else {
      const before = this.loads;
      const text = await (await fetch(`www/maps/${name}`)).text();
      if (pick !== this.picks || this.loads !== before) return; // another map was picked or loaded meanwhile
      const mine = before + 1; // the count this load makes
      if (await this.load({ kind: 'movingai', text })) {
        // Its scenario file, where the build copied one, unless another map came meanwhile.
        const scen = await fetch(`www/maps/${name}.scen`).catch(() => null);
        try {
          const set = scen?.ok ? await this.tasks.fromFile(`${name}.scen`, await scen.text()) : null;
          if (set && this.loads === mine) this.tasks.show(set);
        } catch (e) {
          if (this.loads === mine) this.showError(`${name}.scen: ${e.message}`);
        }
      }
    }
    this.play();
  }
}
