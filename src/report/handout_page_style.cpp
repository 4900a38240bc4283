/// @file
/// The interactive page's style sheet (system fonts only: the page loads nothing).
#include "report/handout_page.hpp"

namespace rotproof::handout {

const char* handout_page_style() {
  return R"(body{font-family:"DejaVu Sans",sans-serif;max-width:70em;margin:1em auto;padding:0 1em;color:#000;background:#fff}
h1{font-size:1.4em;margin-bottom:.3em}
.note{font-size:.85em;color:#333}
.page{display:flex;flex-wrap:wrap;gap:1.5em;align-items:flex-start}
.left{flex:1 1 430px;max-width:430px}.right{flex:1 1 24em;font-size:.9em}
#sliders label{display:grid;grid-template-columns:11em 1fr 3em;align-items:center;gap:.5em;margin:.3em 0}
#sliders input{width:100%}
#sliders output{font-variant-numeric:tabular-nums;text-align:right}
#picture{border:1px solid #999;background:#fff;display:block;width:100%;height:auto}
table.matrix{border-collapse:collapse;border-left:1px solid #000;border-right:1px solid #000;margin:.3em 0}
table.matrix td{padding:.1em .6em;text-align:right;font-family:"DejaVu Sans Mono",monospace}
.exact{font-family:"DejaVu Sans Mono",monospace;overflow-wrap:anywhere}
#singular{font-weight:bold;border:3px dashed #000;padding:.3em .5em;display:inline-block}
#singular[hidden]{display:none}
#others{max-height:10em;overflow:auto;font-family:"DejaVu Sans Mono",monospace}
)";
}

}  // namespace rotproof::handout
