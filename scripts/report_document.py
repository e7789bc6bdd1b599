"""The report as a list of blocks (called by report.py), and its two renderings: report.md
(Markdown) and report.html (one page with its own style). A block is ("h", level, text),
("p", text), ("img", path, caption), ("link", path, text) or ("table", head, rows); **bold** and
`code` in the text are the only markup."""

import html
import os
import re

from report_data import write_atomic


def alt_of(block):
    """An image block's alt text: its caption up to the first ':' if short, else the file stem."""
    head = block[2].split(":")[0]
    return head if len(head) <= 40 else os.path.splitext(os.path.basename(block[1]))[0]


class Document:
    """The report's blocks, in order: h, p, img, table and link add one."""

    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def img(self, path, caption):
        self.blocks.append(("img", path, caption))

    def table(self, head, rows):
        self.blocks.append(("table", head, rows))

    def link(self, path, text):
        self.blocks.append(("link", path, text))

    def write_markdown(self, out):
        """OUT/report.md."""
        blocks = self.blocks
        md = []
        for b in blocks:
            if b[0] == "h":
                md.append("#" * b[1] + " " + b[2] + "\n")
            elif b[0] == "p":
                md.append(b[1] + "\n")
            elif b[0] == "img":
                md.append("![%s](%s)\n\n*%s*\n" % (alt_of(b), b[1], b[2]))
            elif b[0] == "link":
                md.append("[%s](%s)\n" % (b[2], b[1]))
            else:
                md.append("| " + " | ".join(b[1]) + " |\n|" + "---|" * len(b[1]))
                for r in b[2]:
                    md.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
                md.append("")
        write_atomic(os.path.join(out, "report.md"), "\n".join(md) + "\n")

    def write_html(self, out, seconds):
        """OUT/report.html, its footer saying it took seconds."""
        blocks = self.blocks
        hb = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>ikbench report</title><style>"
              "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;"
              "line-height:1.45;color:#222}table{border-collapse:collapse;margin:1em 0;"
              "font-size:90%}th,td{border:1px solid #bbb;padding:4px 8px;text-align:left}"
              "th{background:#eee}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
              "figcaption{font-style:italic;color:#444}code{background:#f3f3f3;padding:0 3px}"
              "</style></head><body>"]
        for b in blocks:
            if b[0] == "h":
                hb.append("<h%d>%s</h%d>" % (b[1], inline(b[2]), b[1]))
            elif b[0] == "p":
                hb.append("<p>%s</p>" % inline(b[1]))
            elif b[0] == "img":
                hb.append("<figure><img src='%s' alt='%s'><figcaption>%s</figcaption></figure>"
                          % (html.escape(b[1]), html.escape(alt_of(b)), inline(b[2])))
            elif b[0] == "link":
                hb.append("<p><a href='%s'>%s</a></p>" % (html.escape(b[1]), html.escape(b[2])))
            else:
                hb.append("<table><tr>" + "".join("<th>%s</th>" % inline(h) for h in b[1]) + "</tr>")
                for r in b[2]:
                    hb.append("<tr>" + "".join("<td>%s</td>" % inline(str(c)) for c in r) + "</tr>")
                hb.append("</table>")
        hb.append("<p><small>generated in %.1f s by scripts/report.py</small></p></body></html>"
                  % seconds)
        write_atomic(os.path.join(out, "report.html"), "\n".join(hb) + "\n")


def inline(t):
    """Text for HTML: escaped, with **bold** and `code` marked up."""
    t = html.escape(t)
    t = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", t)
    return re.sub(r"`(.+?)`", r"<code>\1</code>", t)
