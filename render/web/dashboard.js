// The sweep dashboard (docs/viewer.md): `vomcts report DIR --html`. The
// summary table (every column of summary.csv), the figures, and the episode
// table that filters by scenario, planner and outcome; a row opens its
// episode: its numbers, its replay page when the sweep kept its record, and
// the commands that make one.
"use strict";
(function () {
  const DATA = JSON.parse(document.getElementById("vomcts-data").textContent);
  const ROWS_SHOWN = 500;  // table rows drawn at once; the count says how many match
  const COLUMNS = DATA.columns;
  const col = Object.fromEntries(COLUMNS.map((c, i) => [c, i]));

  function esc(s) {
    return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
  }
  /// RFC 4180 fields: quoted ones may hold commas, quotes ("") and newlines.
  function parseCsv(text) {
    const rows = [];
    let row = [], field = "", quoted = false;
    for (let i = 0; i < text.length; ++i) {
      const c = text[i];
      if (quoted) {
        if (c === '"' && text[i + 1] === '"') { field += '"'; ++i; }
        else if (c === '"') quoted = false;
        else field += c;
      } else if (c === '"') quoted = true;
      else if (c === ",") { row.push(field); field = ""; }
      else if (c === "\n") { row.push(field); rows.push(row); row = []; field = ""; }
      else if (c !== "\r") field += c;
    }
    if (field !== "" || row.length) { row.push(field); rows.push(row); }
    return rows;
  }
  const isNumber = (s) => s !== "" && Number.isFinite(Number(s));
  function numberText(v) {
    if (typeof v !== "number") return v === null || v === undefined ? "–" : String(v);
    return Number.isInteger(v) ? String(v) : v.toPrecision(4);
  }

  function buildSummary() {
    const rows = parseCsv(DATA.summary_csv);
    if (!rows.length) return;
    const [head, ...body] = rows;
    let h = "<tr>" + head.map((c) => "<th>" + esc(c) + "</th>").join("") + "</tr>";
    for (const r of body)
      h += "<tr>" + r.map((c) => '<td class="' + (isNumber(c) ? "" : "text") + '">' +
        esc(isNumber(c) ? numberText(Number(c)) : c) + "</td>").join("") + "</tr>";
    document.getElementById("summary").innerHTML = h;
  }

  function buildFigures() {
    const box = document.getElementById("figures");
    if (!DATA.figures.length) {
      document.getElementById("figures-section").hidden = true;
      return;
    }
    for (const f of DATA.figures) {
      const img = document.createElement("img");
      img.alt = img.title = f.name;
      img.src = "data:image/png;base64," + f.png;
      box.append(img);
    }
  }

  const selects = {
    scenario: document.getElementById("filter-scenario"),
    planner: document.getElementById("filter-planner"),
    outcome: document.getElementById("filter-outcome"),
  };
  function buildFilters() {
    for (const [name, select] of Object.entries(selects)) {
      const values = [...new Set(DATA.rows.map((r) => r[col[name]]))].sort();
      select.innerHTML = '<option value="">all</option>' +
        values.map((v) => '<option value="' + esc(v) + '">' + esc(v) + "</option>").join("");
      select.addEventListener("change", drawEpisodes);
    }
  }

  let matching = [];
  function drawEpisodes() {
    const want = Object.fromEntries(Object.entries(selects).map(([k, s]) => [k, s.value]));
    matching = DATA.rows.filter((r) => Object.entries(want).every(([k, v]) => v === "" || r[col[k]] === v));
    const shown = matching.slice(0, ROWS_SHOWN);
    const textColumns = new Set(["key", "scenario", "planner", "params", "outcome", "hash", "record"]);
    let h = "<tr>" + COLUMNS.map((c) => '<th class="' + (textColumns.has(c) ? "text" : "") + '">' + esc(c) + "</th>").join("") + "</tr>";
    shown.forEach((r, i) => {
      h += '<tr class="episode" data-index="' + i + '">' + r.map((v, j) =>
        '<td class="' + (textColumns.has(COLUMNS[j]) ? "text" : "") + '">' + esc(numberText(v)) + "</td>").join("") + "</tr>";
    });
    document.getElementById("episodes").innerHTML = h;
    document.getElementById("episode-count").textContent = matching.length + " of " + DATA.rows.length +
      " episodes" + (matching.length > ROWS_SHOWN ? " (the first " + ROWS_SHOWN + " shown)" : "");
    document.body.dataset.matching = String(matching.length);
    document.getElementById("episode-detail").hidden = true;
  }

  function openEpisode(i) {
    const r = matching[i];
    const get = (c) => r[col[c]];
    document.querySelectorAll("#episodes tr.selected").forEach((t) => t.classList.remove("selected"));
    const tr = document.querySelector('#episodes tr[data-index="' + i + '"]');
    if (tr) tr.classList.add("selected");
    const name = String(get("key")).replace(/[/]/g, "~").replace(/,/g, "+");
    let h = "<h3>" + esc(get("key")) + "</h3><table>";
    for (const c of COLUMNS) h += "<tr><td>" + esc(c) + "</td><td>" + esc(numberText(get(c))) + "</td></tr>";
    h += "</table>";
    if (get("record")) {
      const page = String(get("record")).replace(/\.json$/, ".html");
      h += '<p>replay: <a id="episode-replay" href="' + esc(page) + '">' + esc(page) +
        "</a> (made by:)</p><code>vomcts view " + esc(DATA.dir + "/" + get("record")) + " --out " +
        esc(DATA.dir + "/" + page) + "</code>";
    } else {
      const sets = String(get("params")).split(",").filter((p) => p).map((p) => " --set " + p).join("");
      h += "<p>the sweep kept no record of this episode (<code style=\"display:inline\">records: true</code> in the " +
        "spec keeps them); these commands make its replay page, with the scenario file the spec (" +
        esc(DATA.spec) + ") names '" + esc(get("scenario")) + "':</p><code>vomcts run SCENARIO.yaml --planner " +
        esc(get("planner_name")) + esc(sets) + " --seed " + esc(get("seed")) + " --out " + esc(name) +
        ".json &amp;&amp; vomcts view " + esc(name) + ".json</code>";
    }
    const detail = document.getElementById("episode-detail");
    detail.innerHTML = h;
    detail.hidden = false;
    detail.dataset.key = String(get("key"));
  }

  document.getElementById("episodes").addEventListener("click", (ev) => {
    const tr = ev.target.closest("tr.episode");
    if (tr) openEpisode(Number(tr.dataset.index));
  });
  const info = DATA.sweep || {};
  document.getElementById("title").textContent = "sweep: " + (info.name || DATA.dir);
  document.getElementById("subtitle").textContent = (info.description ? info.description + "  |  " : "") +
    DATA.rows.length + " episodes in " + DATA.dir + "  |  " + DATA.generator;
  document.title = document.getElementById("title").textContent + " - vomcts";
  buildSummary();
  buildFigures();
  buildFilters();
  drawEpisodes();
  /// For tests and measurements (tests/viewer).
  window.vomctsDashboard = {
    rows: DATA.rows.length,
    readyMs: performance.now(),
    matching: () => matching.length,
    openEpisode,
  };
})();
