// The route controls: the route switch, the spacing field beside it and the line that names
// the driving mode. The spacing field holds a whole number from 1 to MAX_SPACING.
import { typedWhole } from './ui.js';
import { MAX_SPACING } from './share.js';

const $ = (id) => document.getElementById(id);

export class RouteControls {
  constructor() {
    /** The spacing last taken (a refused one puts the field back to it). */
    this.spacing = Number($('spacing').value);
    $('spacing').max = String(MAX_SPACING);
  }

  /** The route as the worker takes it ({ on, spacing }). */
  setting() {
    return { on: $('route').checked, spacing: Number($('spacing').value) };
  }

  /** The route a scenario JSON records: the spacing, or `null` for the paper's pure mode. */
  shared() {
    return $('route').checked ? this.spacing : null;
  }

  /** Names the driving mode beside the switch. */
  showMode() {
    $('route-mode').textContent = $('route').checked ? 'route-guided: the policy drives between waypoints' : "the paper's pure mode: the policy drives for the goal";
  }

  /** Takes the spacing as typed: `null`, or why it is refused (the field put back). */
  take() {
    const typed = typedWhole($('spacing'), 'waypoint spacing', 1, MAX_SPACING);
    if (typed.error) {
      $('spacing').value = this.spacing;
      return `${typed.error} (the spacing stays ${this.spacing})`;
    }
    this.spacing = typed.value;
    return null;
  }

  /** The field as it stands now is the spacing taken (a scenario set it). */
  keep() {
    this.spacing = Number($('spacing').value);
  }
}
