using System;
using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>Lays out one panel per scenario in a grid (up to three columns, a short last row centred) and writes the whole SVG document.</summary>
    internal static class FigureWriter
    {
        const double k_Gap = 12;
        const double k_Footer = 30;

        const string k_Style =
            "text{font-family:'DejaVu Sans',Verdana,Arial,sans-serif}"
            + ".title{font-size:16px;font-weight:bold;fill:#222}"
            + ".small{font-size:11.5px}.legend{font-size:12.5px;fill:#222}.bold{font-weight:bold}"
            + ".tick{font-size:11px;fill:#666}.grid{stroke:#e6e6ea;stroke-width:1}.axis{stroke:#b8b8c4;stroke-width:1.2}"
            + ".halo{paint-order:stroke;stroke:#fff;stroke-width:3.5px;stroke-linejoin:round}";

        /// <summary>Most panels one drawing holds (16 rows of 3); later scenarios are counted in the footer, not drawn.</summary>
        public const int MaxPanels = 48;

        public static string Render(List<ScenePanel> all, string source)
        {
            List<ScenePanel> panels = all.Count > MaxPanels ? all.GetRange(0, MaxPanels) : all;
            int columns = panels.Count <= 3 ? Math.Max(1, panels.Count) : panels.Count == 4 ? 2 : 3;
            int rows = (panels.Count + columns - 1) / columns;
            double width = k_Gap + columns * (PanelRenderer.Width + k_Gap);
            double height = k_Gap + rows * (PanelRenderer.Height + k_Gap) + k_Footer;
            var svg = new Svg();
            svg.Raw("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Svg.N(width) + "\" height=\"" + Svg.N(height)
                + "\" viewBox=\"0 0 " + Svg.N(width) + " " + Svg.N(height) + "\">");
            svg.Raw("<title>" + Svg.Escape("Touchdown landing predictions: " + source) + "</title>");
            svg.Raw("<style>" + k_Style + "</style>");
            svg.Rect(0, 0, width, height, "fill=\"#f3f3f6\"");
            for (int i = 0; i < panels.Count; i++)
            {
                // A short last row is centred, so no empty cell is left at its end.
                int inRow = Math.Min(columns, panels.Count - i / columns * columns);
                double x = k_Gap + (columns - inRow) * (PanelRenderer.Width + k_Gap) / 2 + (i % columns) * (PanelRenderer.Width + k_Gap);
                double y = k_Gap + (i / columns) * (PanelRenderer.Height + k_Gap);
                PanelRenderer.Paint(svg, panels[i], x, y, i);
            }
            string more = all.Count > panels.Count
                ? " \u00b7 the first " + panels.Count + " of " + all.Count + " scenarios drawn (predict lists them all)" : "";
            svg.Text(k_Gap + 4, height - 12, "Touchdown CLI \u00b7 " + source + " \u00b7 y up, world units (m)" + more, "class=\"tick\"");
            svg.Raw("</svg>");
            return svg.ToString();
        }
    }
}
