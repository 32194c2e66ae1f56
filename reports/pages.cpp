#include "reports/pages.h"

#include "reports/markup.h"

namespace solverlab {

std::string nav_bar(const std::vector<PageLink>& pages, const std::string& current, const std::string& up) {
  std::string h = "<nav class=\"bar\">";
  for (const auto& p : pages) {
    if (p.file == current)
      h += "<b>" + html_escape(p.label) + "</b>\n";  // the newline: where the bar may wrap
    else
      h += "<a href=\"" + html_escape(up + p.file) + "\">" + html_escape(p.label) + "</a>\n";
  }
  return h + "</nav>\n";
}

const char* sort_script() {
  return R"(document.addEventListener('click',function(e){var th=e.target.closest('table.sortable th');if(!th)return;
var t=th.closest('table'),b=t.tBodies[0],i=Array.prototype.indexOf.call(th.parentNode.children,th),d=th.dataset.dir==='1'?-1:1;
var num=function(s){var x=parseFloat(s);return isNaN(x)?null:x};
var rows=Array.prototype.slice.call(b.rows);rows.sort(function(r,s){var a=r.cells[i].textContent,c=s.cells[i].textContent,x=num(a),y=num(c);
return d*(x!==null&&y!==null?x-y:a.localeCompare(c))});rows.forEach(function(r){b.appendChild(r)});th.dataset.dir=d===1?'1':'-1';});)";
}

std::string page_start(const std::string& title, const std::string& style, const std::string& nav) {
  return "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
         "content=\"width=device-width\"><title>" +
         html_escape(title) + "</title><style>" + style + "</style><script>" + sort_script() +
         "</script></head><body>\n" + nav;
}

}  // namespace solverlab
